// Placement of a body's simulation frame (centre of mass, principal axes) in
// its shape coordinates, and conversions between the two.
#pragma once

#include <Eigen/Geometry>

#include "bodies/body_description.h"
#include "bodies/principal_axes.h"
#include "sph/real.h"

namespace floatsph {

struct BodyFrame {
  Vec3 center_of_mass = Vec3::Zero();  // shape coordinates
  PrincipalAxes axes;                  // axes.rotation: principal -> shape

  // Principal-frame coordinates of a shape point.
  Vec3 to_principal(const Vec3& shape_point) const {
    return axes.rotation.conjugate() * (shape_point - center_of_mass);
  }
  // Shape -> world orientation from the principal -> world one, and back.
  Eigen::Quaterniond shape_orientation(const Eigen::Quaterniond& principal_to_world) const {
    return principal_to_world * axes.rotation.conjugate();
  }
  Eigen::Quaterniond principal_orientation(const Eigen::Quaterniond& shape_to_world) const {
    return shape_to_world * axes.rotation;
  }
};

BodyFrame body_frame(const BodyDescription& body);

// A 2D body's orientation with the out-of-plane parts set exactly to zero.
Eigen::Quaterniond planar_orientation(const Eigen::Quaterniond& q);

}  // namespace floatsph
