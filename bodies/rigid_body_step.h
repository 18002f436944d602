// One semi-implicit (symplectic) Euler step of a rigid body, written to match
// Bullet's btDiscreteDynamicsWorld step for a body without contacts: velocity
// first (with Bullet's implicit body-frame gyroscopic term), then position
// with the new velocity and orientation by the exponential map.
#pragma once

#include <Eigen/Geometry>

#include "sph/real.h"

namespace floatsph {

// State in the principal frame (origin at the centre of mass).
struct RigidBodyState {
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // principal -> world
  Vec3 linear_velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

struct RigidBodyProperties {
  Real mass = 1;
  Vec3 moments = Vec3::Ones();  // principal moments of inertia
  Vec3 linear_factor = Vec3::Ones();
  Vec3 angular_factor = Vec3::Ones();
};

// force and torque (about the centre of mass) in the world frame; the
// locked directions are removed here.
void rigid_body_step(RigidBodyState& s, const RigidBodyProperties& p, const Vec3& force,
                     const Vec3& torque, Real dt);

// Velocity change of the gyroscopic term over dt: one Newton step on the
// implicit Euler form of Euler's equations in the body frame, as Bullet's
// BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY.
Vec3 gyroscopic_velocity_change(const Eigen::Quaterniond& orientation, const Vec3& moments,
                                const Vec3& angular_velocity, Real dt);

// Orientation after turning at angular velocity w for dt (exponential map).
Eigen::Quaterniond integrate_orientation(const Eigen::Quaterniond& q, const Vec3& w, Real dt);

}  // namespace floatsph
