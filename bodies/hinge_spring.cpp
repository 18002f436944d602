#include "bodies/hinge_spring.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace floatsph {

HingeSpring::HingeSpring(const HingeDescription& hinge, const Eigen::Quaterniond& q_a0,
                         const Eigen::Quaterniond& q_b0)
    : hinge_(hinge), q_a0_inv_(q_a0.conjugate()), q_b0_inv_(q_b0.conjugate()) {
  if (!(hinge.axis.norm() > 0)) throw std::invalid_argument("hinge axis must be non-zero");
  axis0_ = hinge.axis.normalized();
}

Real HingeSpring::angle(const Eigen::Quaterniond& q_a, const Eigen::Quaterniond& q_b) const {
  // Turns since the start (world frame), and a's turn relative to b expressed
  // in the initial frame, where the hinge axis is axis0_.
  const Eigen::Quaterniond turn_a = q_a * q_a0_inv_;
  const Eigen::Quaterniond turn_b = q_b * q_b0_inv_;
  const Eigen::Quaterniond rel = turn_b.conjugate() * turn_a;
  const Real raw = 2.0 * std::atan2(rel.vec().dot(axis0_), rel.w());
  // Continue from the previous angle (raw is known modulo 2 pi).
  constexpr Real two_pi = 2.0 * std::numbers::pi;
  return raw + two_pi * std::round((angle_ - raw) / two_pi);
}

Vec3 HingeSpring::torque(const Eigen::Quaterniond& q_a, const Eigen::Quaterniond& q_b,
                         const Vec3& w_a, const Vec3& w_b) {
  angle_ = angle(q_a, q_b);
  const Vec3 axis = (q_b * q_b0_inv_) * axis0_;
  const Real rate = (w_a - w_b).dot(axis);
  return -(hinge_.stiffness * (angle_ - hinge_.rest_angle) + hinge_.damping * rate) * axis;
}

}  // namespace floatsph
