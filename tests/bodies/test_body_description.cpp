#include <gtest/gtest.h>

#include <cmath>

#include "bodies/angle_2d.h"
#include "bodies/body_description.h"
#include "bodies/principal_axes.h"

namespace floatsph {
namespace {

TEST(BodyDescription, FromDensityUsesTheSolidAndDimensionDefaults) {
  const Shape wedge = Shape::wedge_2d(0.6, 30);
  const BodyDescription b = make_body("w", wedge, 900);
  EXPECT_NEAR(b.mass, 900 * wedge.measure(), 1e-12);
  EXPECT_EQ(b.center_of_mass, wedge.centroid());
  EXPECT_NEAR((b.inertia - wedge.inertia_about_centroid(900)).norm(), 0, 1e-12);
  EXPECT_EQ(b.linear_factor, Vec3(1, 0, 1));
  EXPECT_EQ(b.angular_factor, Vec3(0, 1, 0));
  EXPECT_EQ(b.motion, MotionKind::Free);
  const BodyDescription s = make_body_with_mass("s", Shape::sphere(0.1), 2.0);
  EXPECT_EQ(s.mass, 2.0);
  EXPECT_NEAR(s.inertia(0, 0), 0.4 * 2.0 * 0.01, 1e-15);
  EXPECT_EQ(s.linear_factor, Vec3::Ones());
}

TEST(BodyDescription, ParallelAxisForAnOffsetCentreOfMass) {
  const Shape box = Shape::box_3d(Vec3(1, 1, 1));
  const Mat3 i = uniform_inertia_about(box, 6.0, Vec3(0, 0, 0.5));
  EXPECT_NEAR(i(0, 0), 1.0 + 6.0 * 0.25, 1e-14);
  EXPECT_NEAR(i(1, 1), 1.0 + 6.0 * 0.25, 1e-14);
  EXPECT_NEAR(i(2, 2), 1.0, 1e-14);
}

TEST(BodyDescription, Validation) {
  BodyDescription b = make_body("b", Shape::box_2d(1, 1), 1000);
  EXPECT_NO_THROW(validate_body_description(b));
  b.position.y() = 0.1;
  EXPECT_THROW(validate_body_description(b), std::invalid_argument);
  b.position.y() = 0;
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Vec3::UnitX()));
  EXPECT_THROW(validate_body_description(b), std::invalid_argument);
  b.orientation = quaternion_from_angle_2d(0.4);
  b.mass = 0;
  EXPECT_THROW(validate_body_description(b), std::invalid_argument);
  b.motion = MotionKind::Fixed;  // a fixed body needs no mass
  EXPECT_NO_THROW(validate_body_description(b));
  b.motion = MotionKind::Prescribed;
  b.prescribed = PrescribedMotion::constant_velocity(Vec3(1, 0, 0), Vec3(0, 0, 1));
  EXPECT_THROW(validate_body_description(b), std::invalid_argument);  // turns out of plane
  b.prescribed = PrescribedMotion::constant_velocity(Vec3(1, 0, 0), Vec3(0, 1, 0));
  EXPECT_NO_THROW(validate_body_description(b));
  BodyDescription c = make_body("c", Shape::box_3d(Vec3(1, 2, 3)), 1000);
  c.inertia(0, 0) = -1;
  EXPECT_THROW(validate_body_description(c), std::invalid_argument);
}

TEST(PrincipalAxes, PlanarRotationDiagonalisesTheSection) {
  const Shape l = Shape::polygon_2d({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  const Mat3 i = l.inertia_about_centroid(1.0);
  const PrincipalAxes pa = principal_axes(i, true);
  EXPECT_EQ(pa.rotation.x(), 0.0);
  EXPECT_EQ(pa.rotation.z(), 0.0);
  const Mat3 q = pa.rotation.toRotationMatrix();
  const Mat3 back = q * pa.moments.asDiagonal() * q.transpose();
  EXPECT_NEAR((back - i).norm(), 0, 1e-12);
  EXPECT_EQ(pa.moments.y(), i(1, 1));
  const PrincipalAxes diag =
      principal_axes(Shape::box_3d(Vec3(1, 2, 3)).inertia_about_centroid(1), false);
  EXPECT_EQ(diag.rotation.w(), 1.0);
}

}  // namespace
}  // namespace floatsph
