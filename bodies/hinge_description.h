// A revolute joint (hinge) between a body and the ground or another body,
// with an optional rotational spring and damper.
#pragma once

#include <string>

#include "sph/real.h"

namespace floatsph {

struct HingeDescription {
  std::string name;
  int body_a = 0;             // index returned by BodyEngine::add_body
  int body_b = -1;            // -1: hinged to the ground
  Vec3 pivot = Vec3::Zero();  // world point, at the bodies' initial poses
  Vec3 axis = Vec3::UnitY();  // world direction at the initial poses (2D: y)
  // Spring torque on body_a: -(stiffness (theta - rest_angle) + damping theta_dot)
  // about +axis (body_b gets the opposite), theta the right-handed turn of a
  // relative to b (or the ground) about +axis since the start. Note that with
  // axis +y a positive theta is clockwise in the 2D x-z view.
  Real stiffness = 0;   // N m/rad (per metre in 2D)
  Real damping = 0;     // N m s/rad
  Real rest_angle = 0;  // rad
};

}  // namespace floatsph
