#include "bodies/body_frame.h"

namespace floatsph {

BodyFrame body_frame(const BodyDescription& body) {
  BodyFrame f;
  f.center_of_mass = body.center_of_mass;
  f.axes = principal_axes(body.inertia, body.shape.is_2d());
  return f;
}

Eigen::Quaterniond planar_orientation(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(q.w(), 0.0, q.y(), 0.0).normalized();
}

}  // namespace floatsph
