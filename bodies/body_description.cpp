#include "bodies/body_description.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace floatsph {
namespace {

void fail(const BodyDescription& b, const std::string& why) {
  throw std::invalid_argument("body '" + b.name + "': " + why);
}

}  // namespace

BodyDescription make_body_with_mass(std::string name, const Shape& shape, Real mass) {
  BodyDescription b;
  b.name = std::move(name);
  b.shape = shape;
  b.mass = mass;
  b.center_of_mass = shape.centroid();
  b.inertia = shape.inertia_about_centroid(mass / shape.measure());
  if (shape.is_2d()) {
    b.linear_factor = Vec3(1, 0, 1);
    b.angular_factor = Vec3(0, 1, 0);
  }
  return b;
}

BodyDescription make_body(std::string name, const Shape& shape, Real density) {
  return make_body_with_mass(std::move(name), shape, density * shape.measure());
}

Mat3 uniform_inertia_about(const Shape& shape, Real mass, const Vec3& point) {
  const Vec3 d = point - shape.centroid();
  return shape.inertia_about_centroid(mass / shape.measure()) +
         mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

void validate_body_description(const BodyDescription& b) {
  if (!b.position.allFinite() || !b.center_of_mass.allFinite() || !b.inertia.allFinite() ||
      !b.orientation.coeffs().allFinite() || !std::isfinite(b.mass) ||
      !b.initial_linear_velocity.allFinite() || !b.initial_angular_velocity.allFinite()) {
    fail(b, "non-finite value in the description");
  }
  if (std::abs(b.orientation.norm() - 1.0) > 1e-6) fail(b, "orientation is not a unit quaternion");
  if (b.shape.is_2d()) {
    if (b.position.y() != 0) fail(b, "a 2D body must lie in the x-z plane (position y = 0)");
    const Eigen::Quaterniond q = b.orientation.normalized();
    if (std::abs(q.x()) > 1e-12 || std::abs(q.z()) > 1e-12) {
      fail(b, "a 2D body may only be turned about the y axis");
    }
  }
  if (b.motion == MotionKind::Prescribed && b.shape.is_2d()) {
    const PrescribedMotion& m = b.prescribed;
    bool in_plane = m.angular_velocity().x() == 0 && m.angular_velocity().z() == 0 &&
                    m.linear_velocity().y() == 0 && m.amplitude().y() == 0;
    for (const Vec3& v : m.velocities()) in_plane = in_plane && v.y() == 0;
    if (!in_plane) fail(b, "a 2D body's prescribed motion must stay in the x-z plane");
  }
  if (b.motion != MotionKind::Free) return;
  if (!(b.mass > 0)) {
    std::ostringstream msg;
    msg << "a free body needs a positive mass, got " << b.mass;
    fail(b, msg.str());
  }
  if ((b.inertia - b.inertia.transpose()).norm() > 1e-9 * b.inertia.norm()) {
    fail(b, "inertia must be symmetric");
  }
  const Vec3 moments = Eigen::SelfAdjointEigenSolver<Mat3>(b.inertia).eigenvalues();
  if (!(moments.minCoeff() > 0)) fail(b, "inertia must be positive definite");
}

}  // namespace floatsph
