#include "bodies/rigid_body_step.h"

#include <Eigen/LU>
#include <cmath>

namespace floatsph {
namespace {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

Vec3 gyroscopic_velocity_change(const Eigen::Quaterniond& q, const Vec3& moments, const Vec3& w,
                                Real dt) {
  const Vec3 wb = q.conjugate() * w;
  const Mat3 ib = moments.asDiagonal();
  const Vec3 iw = ib * wb;
  const Vec3 residual = dt * wb.cross(iw);
  const Mat3 jacobian = ib + (skew(wb) * ib - skew(iw)) * dt;
  const Vec3 wb_new = wb - jacobian.partialPivLu().solve(residual);
  return q * wb_new - w;
}

Eigen::Quaterniond integrate_orientation(const Eigen::Quaterniond& q, const Vec3& w, Real dt) {
  // Exponential map: turn by |w| dt about w (Grassia 1998, J. Graphics Tools 3:29).
  const Real rate = w.norm();
  Vec3 v;
  if (rate * dt < 1e-6) {
    // sin(x/2)/x Taylor series, x = rate dt
    v = w * (0.5 * dt - dt * dt * dt * rate * rate / 48.0);
  } else {
    v = w * (std::sin(0.5 * rate * dt) / rate);
  }
  const Eigen::Quaterniond dq(std::cos(0.5 * rate * dt), v.x(), v.y(), v.z());
  return (dq * q).normalized();
}

void rigid_body_step(RigidBodyState& s, const RigidBodyProperties& p, const Vec3& force,
                     const Vec3& torque, Real dt) {
  const Mat3 r = s.orientation.toRotationMatrix();
  const Mat3 inv_inertia_world = r * p.moments.cwiseInverse().asDiagonal() * r.transpose();
  const Vec3 gyro = gyroscopic_velocity_change(s.orientation, p.moments, s.angular_velocity, dt);
  s.linear_velocity += force.cwiseProduct(p.linear_factor) * (dt / p.mass);
  s.angular_velocity += inv_inertia_world * torque.cwiseProduct(p.angular_factor) * dt +
                        gyro.cwiseProduct(p.angular_factor);
  s.position += s.linear_velocity * dt;
  s.orientation = integrate_orientation(s.orientation, s.angular_velocity, dt);
}

}  // namespace floatsph
