// Conversions between a 2D body angle and the 3D quaternion stored for it.
//
// 2D runs live in the x-z plane (x right, z up, y out of the plane). A
// positive 2D angle turns the body counter-clockwise in that view. Because
// +y points into the page, a right-handed rotation about +y turns z toward x
// (clockwise in the view): a counter-clockwise angle theta is the rotation by
// -theta about +y, and the 2D angular rate (ccw positive) is -omega_y.
#pragma once

#include <Eigen/Geometry>

#include "sph/real.h"

namespace floatsph {

// Quaternion of a counter-clockwise turn by angle_rad in the x-z view.
Eigen::Quaterniond quaternion_from_angle_2d(Real angle_rad);

// Counter-clockwise angle in (-pi, pi] of a rotation about the y axis. The
// x and z parts of q are ignored (they are zero for a 2D body).
Real angle_2d_from_quaternion(const Eigen::Quaterniond& q);

}  // namespace floatsph
