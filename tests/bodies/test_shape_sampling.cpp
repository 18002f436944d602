// Surface sampling: lengths/areas, spacing, exact outward normals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/convex_decomposition.h"
#include "bodies/shape.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

Real total_area(const std::vector<SurfacePoint>& pts) {
  Real a = 0;
  for (const auto& p : pts) a += p.area;
  return a;
}

// Every point lies on the surface with a unit normal that points outward:
// a small step along it leaves the solid, a step against it enters.
void expect_on_surface_outward(const Shape& s, const std::vector<SurfacePoint>& pts) {
  const BoundingBox bb = s.bounding_box();
  const Real eps = 1e-6 * (bb.max - bb.min).norm();
  for (const auto& p : pts) {
    EXPECT_NEAR(s.signed_distance(p.position), 0.0, 1e-12);
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-14);
    EXPECT_GT(s.signed_distance(p.position + eps * p.normal), 0.5 * eps);
    EXPECT_LT(s.signed_distance(p.position - eps * p.normal), -0.5 * eps);
    // and it is the surface's own normal there
    EXPECT_NEAR((s.closest_surface_point(p.position).normal - p.normal).norm(), 0.0, 1e-12);
    if (s.is_2d()) {
      EXPECT_EQ(p.position.y(), 0.0);
    }
  }
}

TEST(ShapeSampling, Box2dExactPerimeter) {
  const Shape s = Shape::box_2d(1.0, 0.5);
  const auto pts = s.sample_surface(0.1);
  EXPECT_EQ(pts.size(), 30u);
  EXPECT_NEAR(total_area(pts), 3.0, 1e-14);
  for (const auto& p : pts) EXPECT_NEAR(p.area, 0.1, 1e-15);
  expect_on_surface_outward(s, pts);
}

TEST(ShapeSampling, CircleSumsToCircumference) {
  const Real r = 0.5;
  const int n = 40;
  const Shape s = Shape::circle_2d(r);
  const auto pts = s.sample_surface(2 * kPi * r / n);
  EXPECT_EQ(pts.size(), static_cast<std::size_t>(n));
  EXPECT_NEAR(total_area(pts), 2 * kPi * r, 1e-12);
  expect_on_surface_outward(s, pts);
  // neighbours evenly spaced
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR((pts[i].position - pts[(i + 1) % n].position).norm(), 2 * r * std::sin(kPi / n),
                1e-14);
  }
  // a spacing that does not divide still sums to the circumference
  EXPECT_NEAR(total_area(s.sample_surface(0.037)), 2 * kPi * r, 1e-12);
}

TEST(ShapeSampling, WedgeAndPolygonAvoidCorners) {
  const Shape w = Shape::wedge_2d(1.0, 30.0);
  const auto pw = w.sample_surface(0.02);
  EXPECT_NEAR(total_area(pw), w.surface_measure(), 1e-13);
  expect_on_surface_outward(w, pw);
  const Shape l = Shape::polygon_2d({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  const auto pl = l.sample_surface(0.1);
  EXPECT_EQ(pl.size(), 100u);
  EXPECT_NEAR(total_area(pl), 10.0, 1e-13);
  expect_on_surface_outward(l, pl);
  for (const auto& p : pl) {
    for (const auto& v : l.outline()) EXPECT_GT((from_world3<2>(p.position) - v).norm(), 0.049);
  }
}

TEST(ShapeSampling, Box3dExactArea) {
  const Shape s = Shape::box_3d(Vec3(1.0, 0.5, 0.2));
  const auto pts = s.sample_surface(0.1);
  EXPECT_EQ(pts.size(), static_cast<std::size_t>(2 * (50 + 10 + 20)));
  EXPECT_NEAR(total_area(pts), s.surface_measure(), 1e-13);
  expect_on_surface_outward(s, pts);
}

TEST(ShapeSampling, SphereEvenAndComplete) {
  const Shape s = Shape::sphere(0.5);
  const Real h = 0.05;
  const auto pts = s.sample_surface(h);
  EXPECT_NEAR(total_area(pts), kPi, 1e-12);
  EXPECT_NEAR(static_cast<Real>(pts.size()), kPi / (h * h), 1.0);
  expect_on_surface_outward(s, pts);
  // Even: every point's nearest neighbour lies between 0.6 h and 1.4 h away,
  // and the centroid of the points is the centre.
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Real nearest = 1e9;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      if (i != j) nearest = std::min(nearest, (pts[i].position - pts[j].position).norm());
    }
    EXPECT_GT(nearest, 0.6 * h);
    EXPECT_LT(nearest, 1.4 * h);
    mean += pts[i].position;
  }
  EXPECT_LT((mean / pts.size()).norm(), 1e-3);
}

TEST(ShapeSampling, CylinderAreasAndNormals) {
  const Real r = 0.3, l = 1.2;
  const Shape s = Shape::cylinder(r, l, Vec3(0, 0, 1));
  const auto pts = s.sample_surface(0.05);
  EXPECT_NEAR(total_area(pts), 2 * kPi * r * (l + r), 1e-12);
  expect_on_surface_outward(s, pts);
  Real cap = 0;
  for (const auto& p : pts) {
    if (std::abs(p.normal.z()) > 0.5) cap += p.area;
  }
  EXPECT_NEAR(cap, 2 * kPi * r * r, 1e-12);
}

TEST(ConvexDecomposition, LShapeIntoConvexPieces) {
  const Polygon2 l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  const auto tris = triangulate_polygon(l);
  EXPECT_EQ(tris.size(), 4u);
  const auto pieces = convex_decomposition(l);
  EXPECT_EQ(pieces.size(), 2u);
  Real area = 0;
  for (const auto& p : pieces) {
    EXPECT_TRUE(polygon_is_convex(p));
    EXPECT_GT(polygon_signed_area(p), 0);
    area += polygon_signed_area(p);
  }
  EXPECT_NEAR(area, 4.0, 1e-14);
  // A comb with 3 teeth, collinear points included.
  const Polygon2 comb = {{0, 0},    {1, 0},    {2, 0},    {3, 0},    {3, 2},   {2.5, 2}, {2.5, 1},
                         {1.75, 1}, {1.75, 2}, {1.25, 2}, {1.25, 1}, {0.5, 1}, {0.5, 2}, {0, 2}};
  const auto cp = convex_decomposition(comb);
  Real ca = 0;
  for (const auto& p : cp) {
    EXPECT_TRUE(polygon_is_convex(p));
    ca += polygon_signed_area(p);
  }
  EXPECT_NEAR(ca, polygon_signed_area(comb), 1e-13);
  EXPECT_EQ(cp.size(), 4u);  // the base and three teeth
  // A convex polygon stays whole.
  EXPECT_EQ(convex_decomposition({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).size(), 1u);
}

}  // namespace
}  // namespace floatsph
