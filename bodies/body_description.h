// Everything the body engine needs to know about one rigid body.
//
// Frames: the body's shape coordinates are those of its Shape. The centre of
// mass sits at `center_of_mass` in shape coordinates and at `position` in the
// world; a shape point s is in the world at position + R (s - center_of_mass),
// R the rotation of `orientation`. The inertia is about the centre of mass,
// along the shape axes. 2D bodies: mass and inertia per metre of depth.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "bodies/contact_params.h"
#include "bodies/prescribed_motion.h"
#include "bodies/shape.h"
#include "sph/real.h"

namespace floatsph {

enum class MotionKind { Fixed, Prescribed, Free };

struct BodyDescription {
  std::string name;
  Shape shape;
  Vec3 position = Vec3::Zero();  // world position of the centre of mass
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // shape -> world
  Real mass = 0;                                                    // kg (kg/m in 2D)
  Vec3 center_of_mass = Vec3::Zero();                               // shape coordinates
  Mat3 inertia = Mat3::Identity();  // about the centre of mass, shape axes
  MotionKind motion = MotionKind::Free;
  PrescribedMotion prescribed;                   // used when motion == Prescribed
  Vec3 initial_linear_velocity = Vec3::Zero();   // Free bodies, world frame
  Vec3 initial_angular_velocity = Vec3::Zero();  // Free bodies, world frame
  Vec3 linear_factor = Vec3::Ones();             // 1 = free, 0 = locked, per world axis
  Vec3 angular_factor = Vec3::Ones();            // (1,0,1) and (0,1,0) for 2D bodies
  ContactParams contact;
};

// A uniform solid body: mass = density * shape.measure() (the full solid,
// also when the fluid sees only a hollow shell), centre of mass at the
// centroid, exact inertia, and the 2D degrees of freedom for 2D shapes.
BodyDescription make_body(std::string name, const Shape& shape, Real density);

// As make_body, with the mass given (uniform density mass / measure).
BodyDescription make_body_with_mass(std::string name, const Shape& shape, Real mass);

// Inertia about `point` (shape coordinates) of the uniform solid of the given
// mass: centroidal inertia moved by the parallel-axis theorem. Use it with a
// centre of mass set away from the centroid.
Mat3 uniform_inertia_about(const Shape& shape, Real mass, const Vec3& point);

// Throws std::invalid_argument when the description cannot be simulated
// (non-positive mass or inertia for a free body, a 2D body out of the x-z
// plane or turned about anything but y, a non-finite value, ...).
void validate_body_description(const BodyDescription& body);

}  // namespace floatsph
