#include "bodies/prescribed_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace floatsph {

PrescribedMotion::PrescribedMotion() = default;

PrescribedMotion PrescribedMotion::constant_velocity(const Vec3& velocity,
                                                     const Vec3& angular_velocity) {
  PrescribedMotion m;
  m.kind_ = Kind::ConstantVelocity;
  m.velocity_ = velocity;
  m.angular_velocity_ = angular_velocity;
  return m;
}

PrescribedMotion PrescribedMotion::sinusoid(const Vec3& amplitude, Real period, Real phase_rad,
                                            const Vec3& angular_velocity, Real ramp) {
  if (!(period > 0) || !std::isfinite(period)) {
    throw std::invalid_argument("sinusoid motion: period must be positive");
  }
  if (!(ramp >= 0) || !std::isfinite(ramp)) {
    throw std::invalid_argument("sinusoid motion: ramp must be >= 0");
  }
  PrescribedMotion m;
  m.kind_ = Kind::Sinusoid;
  m.amplitude_ = amplitude;
  m.period_ = period;
  m.phase_ = phase_rad;
  m.ramp_ = ramp;
  m.angular_velocity_ = angular_velocity;
  return m;
}

void PrescribedMotion::ramp_factor(Real t, Real& r, Real& dr, Real& ddr) const {
  if (!(ramp_ > 0) || t >= ramp_) {
    r = 1, dr = 0, ddr = 0;
    return;
  }
  if (t <= 0) {
    r = 0, dr = 0, ddr = 0;
    return;
  }
  const Real a = std::numbers::pi / ramp_;
  r = 0.5 * (1 - std::cos(a * t));
  dr = 0.5 * a * std::sin(a * t);
  ddr = 0.5 * a * a * std::cos(a * t);
}

PrescribedMotion PrescribedMotion::velocity_table(std::vector<Real> times,
                                                  std::vector<Vec3> velocities,
                                                  const Vec3& angular_velocity) {
  if (times.empty() || times.size() != velocities.size()) {
    throw std::invalid_argument(
        "velocity table: needs at least one row and as many velocities as times");
  }
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("velocity table: times must be strictly increasing");
    }
  }
  PrescribedMotion m;
  m.kind_ = Kind::VelocityTable;
  m.times_ = std::move(times);
  m.velocities_ = std::move(velocities);
  m.angular_velocity_ = angular_velocity;
  m.integrals_.assign(m.times_.size(), Vec3::Zero());
  for (std::size_t i = 1; i < m.times_.size(); ++i) {
    const Real dt = m.times_[i] - m.times_[i - 1];
    m.integrals_[i] = m.integrals_[i - 1] + 0.5 * dt * (m.velocities_[i - 1] + m.velocities_[i]);
  }
  return m;
}

PrescribedMotion PrescribedMotion::paddle(const PaddleLayout& layout,
                                          std::shared_ptr<const PaddleDrive> drive) {
  if (!drive) throw std::invalid_argument("paddle motion: no drive");
  if (layout.kind == PaddleKind::Flap && !(layout.arm > 0))
    throw std::invalid_argument("paddle motion: a flap's hinge must lie below the still water");
  PrescribedMotion m;
  m.drive_ = std::move(drive);
  m.layout_ = layout;
  return m;
}

std::size_t PrescribedMotion::segment(Real t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return static_cast<std::size_t>(it - times_.begin()) - 1;
}

Vec3 PrescribedMotion::table_integral(Real t) const {
  const std::size_t n = times_.size();
  if (t <= times_[0]) return velocities_[0] * (t - times_[0]);
  if (t >= times_[n - 1]) return integrals_[n - 1] + velocities_[n - 1] * (t - times_[n - 1]);
  const std::size_t i = segment(t);
  const Real tau = t - times_[i];
  const Real span = times_[i + 1] - times_[i];
  return integrals_[i] + velocities_[i] * tau +
         (velocities_[i + 1] - velocities_[i]) * (0.5 * tau * tau / span);
}

Vec3 PrescribedMotion::displacement(Real t) const {
  switch (kind_) {
    case Kind::ConstantVelocity:
      return velocity_ * t;
    case Kind::Sinusoid: {
      Real r, dr, ddr;
      ramp_factor(t, r, dr, ddr);
      return amplitude_ * (r * std::sin(2.0 * std::numbers::pi * t / period_ + phase_));
    }
    case Kind::VelocityTable:
      return table_integral(t) - table_integral(0.0);
  }
  return Vec3::Zero();
}

Vec3 PrescribedMotion::velocity(Real t) const {
  switch (kind_) {
    case Kind::ConstantVelocity:
      return velocity_;
    case Kind::Sinusoid: {
      const Real w = 2.0 * std::numbers::pi / period_;
      Real r, dr, ddr;
      ramp_factor(t, r, dr, ddr);
      return amplitude_ * (r * w * std::cos(w * t + phase_) + dr * std::sin(w * t + phase_));
    }
    case Kind::VelocityTable: {
      const std::size_t n = times_.size();
      if (t <= times_[0]) return velocities_[0];
      if (t >= times_[n - 1]) return velocities_[n - 1];
      const std::size_t i = segment(t);
      const Real s = (t - times_[i]) / (times_[i + 1] - times_[i]);
      return velocities_[i] + s * (velocities_[i + 1] - velocities_[i]);
    }
  }
  return Vec3::Zero();
}

Vec3 PrescribedMotion::acceleration(Real t) const {
  switch (kind_) {
    case Kind::ConstantVelocity:
      return Vec3::Zero();
    case Kind::Sinusoid: {
      const Real w = 2.0 * std::numbers::pi / period_;
      Real r, dr, ddr;
      ramp_factor(t, r, dr, ddr);
      const Real s = std::sin(w * t + phase_), c = std::cos(w * t + phase_);
      return amplitude_ * ((ddr - r * w * w) * s + 2 * dr * w * c);
    }
    case Kind::VelocityTable: {
      const std::size_t n = times_.size();
      if (t < times_[0] || t >= times_[n - 1]) return Vec3::Zero();
      const std::size_t i = segment(t);
      return (velocities_[i + 1] - velocities_[i]) / (times_[i + 1] - times_[i]);
    }
  }
  return Vec3::Zero();
}

Eigen::Quaterniond PrescribedMotion::rotation(Real t) const {
  const Vec3 rot = angular_velocity_ * t;
  const Real angle = rot.norm();
  if (angle == 0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rot / angle));
}

}  // namespace floatsph
