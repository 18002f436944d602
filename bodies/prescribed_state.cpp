#include "bodies/prescribed_state.h"

namespace floatsph {

BodyState prescribed_state(const BodyDescription& body, Real t) {
  const PrescribedMotion& m = body.prescribed;
  BodyState s;
  s.position = body.position + m.displacement(t);
  s.orientation = (m.rotation(t) * body.orientation).normalized();
  s.linear_velocity = m.velocity(t);
  s.angular_velocity = m.angular_velocity();
  s.linear_acceleration = m.acceleration(t);
  s.angular_acceleration = Vec3::Zero();
  return s;
}

}  // namespace floatsph
