// Principal axes of an inertia tensor. Bullet (and the analytic engine, which
// mirrors it) keep a diagonal inertia, so each body is simulated in the frame
// of its principal axes, centred on the centre of mass.
#pragma once

#include <Eigen/Geometry>

#include "sph/real.h"

namespace floatsph {

struct PrincipalAxes {
  Vec3 moments = Vec3::Ones();  // principal moments of inertia
  // Rotation Q from the principal frame to the shape frame: the columns of Q
  // are the principal axes and inertia = Q diag(moments) Q^T.
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// An already diagonal tensor keeps the shape axes (rotation exactly
// identity). With planar_y (2D bodies) the y axis is kept as a principal
// axis and the rotation is about y only; I_xy and I_yz are ignored.
PrincipalAxes principal_axes(const Mat3& inertia, bool planar_y);

}  // namespace floatsph
