// Angle and spring torque of a hinge from the current body orientations.
#pragma once

#include <Eigen/Geometry>

#include "bodies/hinge_description.h"
#include "sph/real.h"

namespace floatsph {

// Tracks the relative turn of body a against body b about the hinge axis,
// continuous across +-pi.
class HingeSpring {
 public:
  // q_a0, q_b0: initial world orientations (identity for the ground).
  HingeSpring(const HingeDescription& hinge, const Eigen::Quaterniond& q_a0,
              const Eigen::Quaterniond& q_b0);

  // Torque on body a (world frame; body b gets the opposite) for the current
  // orientations and angular velocities. Updates the tracked angle.
  Vec3 torque(const Eigen::Quaterniond& q_a, const Eigen::Quaterniond& q_b, const Vec3& w_a,
              const Vec3& w_b);

  // Angle for the given orientations, continued from the last torque() call.
  Real angle(const Eigen::Quaterniond& q_a, const Eigen::Quaterniond& q_b) const;

  // The angle tracked by the last torque() call (checkpoint state).
  Real tracked_angle() const { return angle_; }
  void set_tracked_angle(Real a) { angle_ = a; }

 private:
  HingeDescription hinge_;
  Vec3 axis0_;  // unit axis, world frame at the start
  Eigen::Quaterniond q_a0_inv_, q_b0_inv_;
  Real angle_ = 0;
};

}  // namespace floatsph
