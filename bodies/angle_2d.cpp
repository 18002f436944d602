#include "bodies/angle_2d.h"

#include <cmath>
#include <numbers>

namespace floatsph {

Eigen::Quaterniond quaternion_from_angle_2d(Real angle_rad) {
  // Rotation by -angle about +y, written out so that x and z are exactly 0.
  const Real half = -0.5 * angle_rad;
  return Eigen::Quaterniond(std::cos(half), 0.0, std::sin(half), 0.0);
}

Real angle_2d_from_quaternion(const Eigen::Quaterniond& q) {
  Real angle = -2.0 * std::atan2(q.y(), q.w());
  constexpr Real pi = std::numbers::pi;
  if (angle > pi) angle -= 2.0 * pi;
  if (angle <= -pi) angle += 2.0 * pi;
  return angle;
}

}  // namespace floatsph
