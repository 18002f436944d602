// Areas, volumes, centroids and inertia of every shape against formulae.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/shape.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

void expect_mat_near(const Mat3& a, const Mat3& b, Real tol) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << i << "," << j;
}

TEST(ShapeMass, Box2d) {
  const Shape s = Shape::box_2d(2.0, 0.5);
  EXPECT_TRUE(s.is_2d());
  EXPECT_DOUBLE_EQ(s.measure(), 1.0);
  EXPECT_DOUBLE_EQ(s.surface_measure(), 5.0);
  EXPECT_EQ(s.centroid(), Vec3::Zero());
  const Real rho = 3.0, m = 3.0;
  Mat3 ref = Mat3::Zero();
  ref(0, 0) = m * (0.25 + 1.0) / 12.0;
  ref(1, 1) = m * (4.0 + 0.25) / 12.0;
  ref(2, 2) = m * (4.0 + 1.0) / 12.0;
  expect_mat_near(s.inertia_about_centroid(rho), ref, 1e-14);
}

TEST(ShapeMass, Circle2d) {
  const Shape s = Shape::circle_2d(0.3);
  EXPECT_NEAR(s.measure(), kPi * 0.09, 1e-15);
  EXPECT_NEAR(s.surface_measure(), 2 * kPi * 0.3, 1e-15);
  const Real rho = 1000, m = rho * kPi * 0.09;
  const Mat3 i = s.inertia_about_centroid(rho);
  EXPECT_NEAR(i(1, 1), 0.5 * m * 0.09, 1e-12);
  EXPECT_NEAR(i(0, 0), m * (3 * 0.09 + 1.0) / 12.0, 1e-12);  // cylinder of length 1
  EXPECT_NEAR(i(2, 2), i(0, 0), 1e-12);
  EXPECT_EQ(i(0, 2), 0.0);
}

TEST(ShapeMass, WedgeIsIsoscelesTriangle) {
  const Real b = 0.6, deadrise = 30.0;
  const Shape s = Shape::wedge_2d(b, deadrise);
  const Real h = 0.5 * b * std::tan(deadrise * kPi / 180.0);
  EXPECT_NEAR(s.measure(), 0.5 * b * h, 1e-15);
  EXPECT_NEAR(s.surface_measure(), b + 2.0 * std::hypot(0.5 * b, h), 1e-15);
  const Vec3 c = s.centroid();
  EXPECT_NEAR(c.x(), 0.0, 1e-15);
  EXPECT_EQ(c.y(), 0.0);
  EXPECT_NEAR(c.z(), 2.0 * h / 3.0, 1e-15);
  const Real rho = 500;
  const Mat3 i = s.inertia_about_centroid(rho);
  // Isosceles triangle about its centroid: b h^3/36 (axis parallel to the
  // base) and h b^3/48 (axis of symmetry).
  const Real szz = b * h * h * h / 36.0, sxx = h * b * b * b / 48.0;
  EXPECT_NEAR(i(1, 1), rho * (sxx + szz), 1e-12);
  EXPECT_NEAR(i(0, 0), rho * (szz + 0.5 * b * h / 12.0), 1e-12);
  EXPECT_NEAR(i(2, 2), rho * (sxx + 0.5 * b * h / 12.0), 1e-12);
  EXPECT_NEAR(i(0, 2), 0.0, 1e-12);
}

TEST(ShapeMass, LShapeEqualsSumOfBoxes) {
  // L made of [0,2]x[0,1] and [0,1]x[1,3].
  const Shape s = Shape::polygon_2d({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  const Real a1 = 2.0, a2 = 2.0;
  const Vec3 c1(1.0, 0, 0.5), c2(0.5, 0, 2.0);
  EXPECT_NEAR(s.measure(), a1 + a2, 1e-14);
  const Vec3 c = (a1 * c1 + a2 * c2) / (a1 + a2);
  EXPECT_NEAR((s.centroid() - c).norm(), 0.0, 1e-14);
  const Real rho = 2.0;
  const Mat3 i1 = Shape::box_2d(2, 1).inertia_about_centroid(rho);
  const Mat3 i2 = Shape::box_2d(1, 2).inertia_about_centroid(rho);
  // Parallel axes for the unit-depth prism pieces (offsets in x and z only).
  auto shifted = [&](const Mat3& ic, Real area, const Vec3& d) {
    const Real m = rho * area;
    return Mat3(ic + m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  const Mat3 ref = shifted(i1, a1, c1 - c) + shifted(i2, a2, c2 - c);
  expect_mat_near(s.inertia_about_centroid(rho), ref, 1e-12);
  EXPECT_GT(std::abs(ref(0, 2)), 0.1);  // the L has a product of inertia
}

TEST(ShapeMass, Box3d) {
  const Shape s = Shape::box_3d(Vec3(1, 2, 3));
  EXPECT_FALSE(s.is_2d());
  EXPECT_DOUBLE_EQ(s.measure(), 6.0);
  EXPECT_DOUBLE_EQ(s.surface_measure(), 22.0);
  const Real m = 6.0 * 10;
  const Mat3 ref = Vec3(m * 13 / 12.0, m * 10 / 12.0, m * 5 / 12.0).asDiagonal();
  expect_mat_near(s.inertia_about_centroid(10), ref, 1e-12);
}

TEST(ShapeMass, Sphere) {
  const Shape s = Shape::sphere(0.5);
  EXPECT_NEAR(s.measure(), 4.0 / 3.0 * kPi * 0.125, 1e-15);
  EXPECT_NEAR(s.surface_measure(), kPi, 1e-15);
  const Real m = 7 * s.measure();
  expect_mat_near(s.inertia_about_centroid(7), Mat3::Identity() * 0.4 * m * 0.25, 1e-14);
}

TEST(ShapeMass, CylinderAlongYAndAlongX) {
  const Real r = 0.2, l = 1.5, rho = 100;
  const Shape y = Shape::cylinder(r, l);
  const Real m = rho * kPi * r * r * l;
  EXPECT_NEAR(y.measure() * rho, m, 1e-12);
  EXPECT_NEAR(y.surface_measure(), 2 * kPi * r * l + 2 * kPi * r * r, 1e-14);
  const Real side = m * (3 * r * r + l * l) / 12.0, spin = 0.5 * m * r * r;
  expect_mat_near(y.inertia_about_centroid(rho),
                  Vec3(side, spin, side).asDiagonal().toDenseMatrix(), 1e-12);
  const Shape x = Shape::cylinder(r, l, Vec3(2, 0, 0));
  expect_mat_near(x.inertia_about_centroid(rho),
                  Vec3(spin, side, side).asDiagonal().toDenseMatrix(), 1e-12);
  const BoundingBox bb = x.bounding_box();
  EXPECT_NEAR(bb.max.x(), 0.5 * l, 1e-15);
  EXPECT_NEAR(bb.max.y(), r, 1e-15);
  EXPECT_NEAR(bb.min.z(), -r, 1e-15);
}

TEST(ShapeMass, BoundingBoxes) {
  const BoundingBox w = Shape::wedge_2d(1.0, 45.0).bounding_box();
  EXPECT_NEAR(w.min.x(), -0.5, 1e-15);
  EXPECT_NEAR(w.max.z(), 0.5, 1e-15);
  EXPECT_EQ(w.min.z(), 0.0);
  EXPECT_EQ(w.min.y(), -0.5);
  EXPECT_EQ(w.max.y(), 0.5);
  const BoundingBox c = Shape::circle_2d(2).bounding_box();
  EXPECT_EQ(c.min, Vec3(-2, -0.5, -2));
}

}  // namespace
}  // namespace floatsph
