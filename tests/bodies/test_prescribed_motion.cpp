#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/prescribed_motion.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

void expect_vec(const Vec3& a, const Vec3& b, Real tol = 1e-12) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << a.transpose() << " vs " << b.transpose();
}

TEST(PrescribedMotion, ConstantVelocity) {
  const auto m = PrescribedMotion::constant_velocity(Vec3(0, 0, -2.5), Vec3(0, 0.3, 0));
  for (Real t : {0.0, 0.013, 1.7}) {
    expect_vec(m.displacement(t), Vec3(0, 0, -2.5 * t));
    expect_vec(m.velocity(t), Vec3(0, 0, -2.5));
    expect_vec(m.acceleration(t), Vec3::Zero());
  }
  const Eigen::Quaterniond q = m.rotation(2.0);
  EXPECT_NEAR(q.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Vec3::UnitY()))), 0,
              1e-12);
  EXPECT_EQ(m.angular_velocity(), Vec3(0, 0.3, 0));
}

TEST(PrescribedMotion, Sinusoid) {
  const Vec3 a(0.1, 0, 0.05);
  const Real period = 0.8, phase = 0.4;
  const auto m = PrescribedMotion::sinusoid(a, period, phase);
  const Real w = 2 * kPi / period;
  for (Real t : {0.0, 0.1, 0.33, 2.05}) {
    expect_vec(m.displacement(t), a * std::sin(w * t + phase));
    expect_vec(m.velocity(t), a * w * std::cos(w * t + phase));
    expect_vec(m.acceleration(t), -a * w * w * std::sin(w * t + phase));
  }
  EXPECT_THROW(PrescribedMotion::sinusoid(a, 0.0, 0.0), std::invalid_argument);
}

TEST(PrescribedMotion, RampedSinusoidStartsAtRestAndReachesTheSinusoid) {
  const Vec3 a(0, 0, 0.01);
  const Real period = 0.6, phase = 0.3, ramp = 1.2;
  const auto m = PrescribedMotion::sinusoid(a, period, phase, Vec3::Zero(), ramp);
  const auto full = PrescribedMotion::sinusoid(a, period, phase);
  // At rest at t = 0 (no jump in position, velocity or acceleration)...
  expect_vec(m.displacement(0), Vec3::Zero());
  expect_vec(m.velocity(0), Vec3::Zero());
  expect_vec(m.acceleration(0), Vec3::Zero(), 1e-12);
  // ...half way up the ramp r = 1/2, and the plain sinusoid after it.
  expect_vec(m.displacement(0.6), 0.5 * full.displacement(0.6));
  for (Real t : {1.2, 1.5, 3.1}) {
    expect_vec(m.displacement(t), full.displacement(t));
    expect_vec(m.velocity(t), full.velocity(t));
    expect_vec(m.acceleration(t), full.acceleration(t), 1e-10);
  }
  // Velocity and acceleration are the derivatives on the ramp (central differences).
  const Real e = 1e-5;
  for (Real t : {0.05, 0.37, 0.9, 1.19}) {
    expect_vec(m.velocity(t), (m.displacement(t + e) - m.displacement(t - e)) / (2 * e), 1e-8);
    expect_vec(m.acceleration(t), (m.velocity(t + e) - m.velocity(t - e)) / (2 * e), 1e-6);
  }
  EXPECT_THROW(PrescribedMotion::sinusoid(a, period, 0, Vec3::Zero(), -1), std::invalid_argument);
}

TEST(PrescribedMotion, VelocityTableIntegratesExactly) {
  // v_z: 0 at t=0.1, -4 at t=0.3, -4 at t=0.5, -1 at t=0.6; held outside.
  const auto m = PrescribedMotion::velocity_table(
      {0.1, 0.3, 0.5, 0.6}, {Vec3(0, 0, 0), Vec3(1, 0, -4), Vec3(1, 0, -4), Vec3(0, 0, -1)});
  // before the table: v = 0, at rest
  expect_vec(m.displacement(0.05), Vec3::Zero());
  expect_vec(m.velocity(0.0), Vec3::Zero());
  // ramp: v = s (1, 0, -4), s = (t - 0.1)/0.2; x = (t-0.1)^2/0.4 (1, 0, -4)
  const Real t1 = 0.2;
  expect_vec(m.velocity(t1), Vec3(0.5, 0, -2));
  expect_vec(m.displacement(t1), Vec3(1, 0, -4) * (0.01 / 0.4));
  expect_vec(m.acceleration(t1), Vec3(5, 0, -20));
  // end of the ramp: 0.1 (1,0,-4)
  const Vec3 x03 = Vec3(0.1, 0, -0.4);
  expect_vec(m.displacement(0.3), x03);
  expect_vec(m.displacement(0.45), x03 + 0.15 * Vec3(1, 0, -4));
  expect_vec(m.acceleration(0.45), Vec3::Zero());
  const Vec3 x05 = x03 + 0.2 * Vec3(1, 0, -4);
  // last segment: v = (1,0,-4) + s ((0,0,-1) - (1,0,-4)), s = (t-0.5)/0.1
  const Real tau = 0.07;
  const Vec3 dv = Vec3(-1, 0, 3);
  expect_vec(m.velocity(0.5 + tau), Vec3(1, 0, -4) + dv * (tau / 0.1));
  expect_vec(m.displacement(0.5 + tau), x05 + Vec3(1, 0, -4) * tau + dv * (0.5 * tau * tau / 0.1));
  expect_vec(m.acceleration(0.5 + tau), dv / 0.1);
  // after: constant (0,0,-1)
  const Vec3 x06 = x05 + 0.1 * 0.5 * (Vec3(1, 0, -4) + Vec3(0, 0, -1));
  expect_vec(m.displacement(1.6), x06 + Vec3(0, 0, -1.0));
  expect_vec(m.velocity(1.6), Vec3(0, 0, -1));
  expect_vec(m.acceleration(1.6), Vec3::Zero());
}

TEST(PrescribedMotion, TableStartingBeforeZeroIsMeasuredFromZero) {
  const auto m = PrescribedMotion::velocity_table({-1.0, 1.0}, {Vec3(0, 0, 0), Vec3(2, 0, 0)});
  // v = t + 1 (x component); displacement from 0: t^2/2 + t
  for (Real t : {0.0, 0.25, 0.9}) {
    expect_vec(m.displacement(t), Vec3(0.5 * t * t + t, 0, 0));
  }
  EXPECT_THROW(PrescribedMotion::velocity_table({0.0, 0.0}, {Vec3::Zero(), Vec3::Zero()}),
               std::invalid_argument);
  EXPECT_THROW(PrescribedMotion::velocity_table({0.0}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace floatsph
