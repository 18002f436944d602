#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/angle_2d.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

TEST(Angle2d, QuarterTurnCounterClockwiseTakesXToZ) {
  const Eigen::Quaterniond q = quaternion_from_angle_2d(0.5 * kPi);
  const Vec3 p = q * Vec3(1, 0, 0);
  EXPECT_NEAR(p.x(), 0.0, 1e-15);
  EXPECT_EQ(p.y(), 0.0);
  EXPECT_NEAR(p.z(), 1.0, 1e-15);
  // and z goes to -x
  const Vec3 r = q * Vec3(0, 0, 1);
  EXPECT_NEAR(r.x(), -1.0, 1e-15);
  EXPECT_NEAR(r.z(), 0.0, 1e-15);
}

TEST(Angle2d, IsMinusRotationAboutY) {
  const Real a = 0.7;
  const Eigen::Quaterniond q = quaternion_from_angle_2d(a);
  const Eigen::Quaterniond ref(Eigen::AngleAxisd(-a, Vec3::UnitY()));
  EXPECT_NEAR(q.angularDistance(ref), 0.0, 1e-15);
  EXPECT_EQ(q.x(), 0.0);
  EXPECT_EQ(q.z(), 0.0);
}

TEST(Angle2d, RoundTripAndWrap) {
  for (Real a : {-3.0, -1.2, 0.0, 0.3, 1.5, 3.1}) {
    EXPECT_NEAR(angle_2d_from_quaternion(quaternion_from_angle_2d(a)), a, 1e-14) << a;
    // the negated quaternion is the same rotation
    const Eigen::Quaterniond q = quaternion_from_angle_2d(a);
    const Eigen::Quaterniond minus(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_NEAR(angle_2d_from_quaternion(minus), a, 1e-14) << a;
  }
  EXPECT_NEAR(angle_2d_from_quaternion(quaternion_from_angle_2d(2 * kPi + 0.25)), 0.25, 1e-14);
  EXPECT_NEAR(angle_2d_from_quaternion(quaternion_from_angle_2d(-0.5 * kPi - 2 * kPi)), -0.5 * kPi,
              1e-14);
}

}  // namespace
}  // namespace floatsph
