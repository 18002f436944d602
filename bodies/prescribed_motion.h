// Prescribed (forced) body motion: the centre of mass follows a given
// displacement history and the body turns at a constant angular velocity;
// or the body is a wavemaker paddle moved by a PaddleDrive
// (bodies/paddle_drive.h), whose state prescribed_state() computes.
//
// Time t is engine time. The centre of mass is at position0 + displacement(t)
// and the orientation is rotation(t) * orientation0, where position0 and
// orientation0 are the body's initial pose.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "bodies/paddle_drive.h"
#include "sph/real.h"

namespace floatsph {

// How the centre of mass moves (also the scene's `prescribed.type`).
enum class PrescribedKind { ConstantVelocity, Sinusoid, VelocityTable };

class PrescribedMotion {
 public:
  using Kind = PrescribedKind;

  PrescribedMotion();  // at rest (constant zero velocity)

  // displacement = v t.
  static PrescribedMotion constant_velocity(const Vec3& velocity,
                                            const Vec3& angular_velocity = Vec3::Zero());
  // displacement = r(t) A sin(2 pi t / T + phase), r = (1 - cos(pi t / ramp)) / 2
  // until t = ramp, then 1 (ramp = 0: no ramp), so that a ramped body starts at
  // rest and without a jump in acceleration.
  static PrescribedMotion sinusoid(const Vec3& amplitude, Real period, Real phase_rad,
                                   const Vec3& angular_velocity = Vec3::Zero(), Real ramp = 0);
  // Velocity linearly interpolated between (times[i], velocities[i]) (times
  // strictly increasing), held at the end values outside the table;
  // displacement is its exact integral from t = 0.
  static PrescribedMotion velocity_table(std::vector<Real> times, std::vector<Vec3> velocities,
                                         const Vec3& angular_velocity = Vec3::Zero());
  // A wavemaker paddle (kind() stays ConstantVelocity at rest; displacement()
  // and rotation() do not describe it, prescribed_state() does).
  static PrescribedMotion paddle(const PaddleLayout& layout,
                                 std::shared_ptr<const PaddleDrive> drive);

  Kind kind() const { return kind_; }
  Vec3 displacement(Real t) const;
  Vec3 velocity(Real t) const;
  // Right-sided at table breakpoints; 0 outside the table.
  Vec3 acceleration(Real t) const;
  // World frame, constant.
  const Vec3& angular_velocity() const { return angular_velocity_; }
  // World-frame rotation since t = 0: exp(omega t).
  Eigen::Quaterniond rotation(Real t) const;

  // Parameters.
  const Vec3& linear_velocity() const { return velocity_; }  // constant velocity
  const Vec3& amplitude() const { return amplitude_; }
  Real period() const { return period_; }
  Real phase() const { return phase_; }
  Real ramp() const { return ramp_; }
  const std::vector<Real>& times() const { return times_; }
  const std::vector<Vec3>& velocities() const { return velocities_; }
  // The paddle's drive (nullptr: not a paddle) and layout.
  const PaddleDrive* paddle_drive() const { return drive_.get(); }
  const PaddleLayout& paddle_layout() const { return layout_; }

 private:
  // Integral of the tabulated velocity from times_[0] to t.
  Vec3 table_integral(Real t) const;
  std::size_t segment(Real t) const;  // i with times_[i] <= t < times_[i+1]
  // The sinusoid's ramp factor r(t) and its first two time derivatives.
  void ramp_factor(Real t, Real& r, Real& dr, Real& ddr) const;

  Kind kind_ = Kind::ConstantVelocity;
  Vec3 velocity_ = Vec3::Zero();
  Vec3 amplitude_ = Vec3::Zero();
  Real period_ = 1;
  Real phase_ = 0;
  Real ramp_ = 0;
  std::vector<Real> times_;
  std::vector<Vec3> velocities_;
  std::vector<Vec3> integrals_;  // table_integral at each times_[i]
  Vec3 angular_velocity_ = Vec3::Zero();
  std::shared_ptr<const PaddleDrive> drive_;
  PaddleLayout layout_;
};

}  // namespace floatsph
