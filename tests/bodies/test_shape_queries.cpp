// Signed distance, inside test and closest surface point.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/shape.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

TEST(ShapeQueries, Box2dDistances) {
  const Shape s = Shape::box_2d(2.0, 1.0);
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 0)), -0.5, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(0.8, 0, 0.1)), -0.2, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(2, 0, 0)), 1.0, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(4, 0, 4.5)), 5.0, 1e-15);  // corner (1, .5): 3-4-5
  EXPECT_NEAR(s.signed_distance(Vec3(0, 7, 0)), -0.5, 1e-15);   // y is ignored in 2D
  EXPECT_TRUE(s.contains(Vec3(0.99, 0, 0.49)));
  EXPECT_FALSE(s.contains(Vec3(1.01, 0, 0)));
  const SurfacePoint c = s.closest_surface_point(Vec3(0.9, 3, 0.1));
  EXPECT_NEAR((c.position - Vec3(1, 0, 0.1)).norm(), 0, 1e-15);
  EXPECT_EQ(c.normal, Vec3(1, 0, 0));
  const SurfacePoint k = s.closest_surface_point(Vec3(2, 0, 1.5));
  EXPECT_NEAR((k.position - Vec3(1, 0, 0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR((k.normal - Vec3(1, 0, 1).normalized()).norm(), 0, 1e-15);
}

TEST(ShapeQueries, CircleAndSphere) {
  const Shape c = Shape::circle_2d(0.5);
  EXPECT_NEAR(c.signed_distance(Vec3(0.3, 0, 0.4)), 0.0, 1e-15);
  EXPECT_NEAR(c.signed_distance(Vec3(0, 0, -2)), 1.5, 1e-15);
  EXPECT_NEAR(c.signed_distance(Vec3(0.1, 0, 0)), -0.4, 1e-15);
  const SurfacePoint p = c.closest_surface_point(Vec3(3, 0, 4));
  EXPECT_NEAR((p.position - Vec3(0.3, 0, 0.4)).norm(), 0, 1e-15);
  EXPECT_NEAR((p.normal - Vec3(0.6, 0, 0.8)).norm(), 0, 1e-15);
  const Shape s = Shape::sphere(1.0);
  EXPECT_NEAR(s.signed_distance(Vec3(1, 2, 2)), 2.0, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0.5, 0)), -0.5, 1e-15);
  const SurfacePoint q = s.closest_surface_point(Vec3(0, 0, -0.2));
  EXPECT_NEAR((q.position - Vec3(0, 0, -1)).norm(), 0, 1e-15);
  EXPECT_NEAR((q.normal - Vec3(0, 0, -1)).norm(), 0, 1e-15);
}

TEST(ShapeQueries, Box3d) {
  const Shape s = Shape::box_3d(Vec3(2, 4, 6));
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 0)), -1.0, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(0, 1.5, 0)), -0.5, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(2, 2, 3)), 1.0, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(2, 3, 4)), std::sqrt(3.0), 1e-15);
  const SurfacePoint p = s.closest_surface_point(Vec3(0.2, -1.9, 0.3));
  EXPECT_NEAR((p.position - Vec3(0.2, -2, 0.3)).norm(), 0, 1e-15);
  EXPECT_EQ(p.normal, Vec3(0, -1, 0));
}

TEST(ShapeQueries, CylinderAlongZ) {
  const Shape s = Shape::cylinder(1.0, 4.0, Vec3(0, 0, 1));
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 0)), -1.0, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 3)), 1.0, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(0.3, 0.4, 1.9)), -0.1, 1e-14);
  EXPECT_NEAR(s.signed_distance(Vec3(0.6, 0.8, 1.9)), 0.0, 1e-14);
  EXPECT_NEAR(s.signed_distance(Vec3(4, 0, 6)), 5.0, 1e-14);  // rim (1, 2): 3-4-5
  EXPECT_NEAR(s.signed_distance(Vec3(0, 3, 0)), 2.0, 1e-14);
  const SurfacePoint p = s.closest_surface_point(Vec3(0, 0.5, 1.0));
  EXPECT_NEAR((p.position - Vec3(0, 1, 1)).norm(), 0, 1e-14);
  EXPECT_NEAR((p.normal - Vec3(0, 1, 0)).norm(), 0, 1e-14);
  const SurfacePoint q = s.closest_surface_point(Vec3(0.1, 0, -1.95));
  EXPECT_NEAR((q.position - Vec3(0.1, 0, -2)).norm(), 0, 1e-14);
  EXPECT_NEAR((q.normal - Vec3(0, 0, -1)).norm(), 0, 1e-14);
}

TEST(ShapeQueries, WedgeEdgesAndCorners) {
  // 90 degree corner at the keel: breadth 2, deadrise 45 -> top at z = 1.
  const Shape s = Shape::wedge_2d(2.0, 45.0);
  const Real r2 = std::sqrt(2.0);
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 0.5)), -0.5 / r2, 1e-15);
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0, -1)), 1.0, 1e-15);   // below the keel
  EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 1.5)), 0.5, 1e-15);  // above the deck
  EXPECT_NEAR(s.signed_distance(Vec3(0.5, 0, 0.5)), 0.0, 1e-15);
  EXPECT_TRUE(s.contains(Vec3(0, 0, 0.9)));
  EXPECT_FALSE(s.contains(Vec3(0.6, 0, 0.5)));
  const SurfacePoint side = s.closest_surface_point(Vec3(1.0, 0, 0.0));
  EXPECT_NEAR((side.position - Vec3(0.5, 0, 0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR((side.normal - Vec3(1, 0, -1) / r2).norm(), 0, 1e-15);
  const SurfacePoint keel = s.closest_surface_point(Vec3(0, 0, -3));
  EXPECT_NEAR(keel.position.norm(), 0, 1e-15);
  EXPECT_NEAR((keel.normal - Vec3(0, 0, -1)).norm(), 0, 1e-15);
  const SurfacePoint on_keel = s.closest_surface_point(Vec3(0, 0, 0));
  EXPECT_NEAR((on_keel.normal - Vec3(0, 0, -1)).norm(), 0, 1e-15);  // bisector
}

TEST(ShapeQueries, ConcavePolygonInsideCorner) {
  const Shape s = Shape::polygon_2d({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  // Inside, near the reflex corner (1, 1): the corner itself is nearest.
  const Vec3 p(0.8, 0, 0.8);
  EXPECT_NEAR(s.signed_distance(p), -std::sqrt(0.08), 1e-15);
  const SurfacePoint in = s.closest_surface_point(p);
  EXPECT_NEAR((in.position - Vec3(1, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((in.normal - Vec3(1, 0, 1).normalized()).norm(), 0, 1e-15);
  // Outside, off the convex corner (2, 1).
  const Vec3 outside(2.5, 0, 1.5);
  EXPECT_NEAR(s.signed_distance(outside), std::sqrt(0.5), 1e-15);
  const SurfacePoint c = s.closest_surface_point(outside);
  EXPECT_NEAR((c.position - Vec3(2, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((c.normal - Vec3(1, 0, 1).normalized()).norm(), 0, 1e-15);
  // Outside in the notch: the nearer of the two notch edges.
  EXPECT_NEAR(s.signed_distance(Vec3(1.5, 0, 1.5)), 0.5, 1e-15);
  EXPECT_TRUE(s.contains(Vec3(0.5, 0, 2.5)));
  EXPECT_FALSE(s.contains(Vec3(1.5, 0, 2.5)));
}

TEST(ShapeQueries, SignedDistanceIsConsistentWithClosestPoint) {
  // For random points, |p - closest| = |signed distance| and the point sits on
  // the surface (distance 0) for every shape.
  const std::vector<Shape> shapes = {
      Shape::box_2d(1.0, 0.4),
      Shape::circle_2d(0.3),
      Shape::wedge_2d(0.8, 25),
      Shape::polygon_2d({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}),
      Shape::box_3d(Vec3(1, 0.5, 0.7)),
      Shape::sphere(0.4),
      Shape::cylinder(0.3, 0.9, Vec3(1, 1, 0))};
  std::srand(1);
  for (const Shape& s : shapes) {
    for (int i = 0; i < 200; ++i) {
      Vec3 p = Vec3::Random() * 1.5;
      if (s.is_2d()) p.y() = 0;
      const SurfacePoint c = s.closest_surface_point(p);
      const Real d = s.signed_distance(p);
      EXPECT_NEAR((p - c.position).norm(), std::abs(d), 1e-12);
      EXPECT_NEAR(s.signed_distance(c.position), 0.0, 1e-12);
      EXPECT_NEAR(c.normal.norm(), 1.0, 1e-14);
      // Outside, the normal points from the surface toward p.
      if (d > 1e-9) {
        EXPECT_NEAR((p - c.position).normalized().dot(c.normal), 1.0, 1e-9);
      }
      if (d < -1e-9) {
        EXPECT_NEAR((c.position - p).normalized().dot(c.normal), 1.0, 1e-9);
      }
    }
  }
}

TEST(ShapeQueries, PolygonValidation) {
  // clockwise
  EXPECT_THROW(Shape::polygon_2d({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), std::invalid_argument);
  // bow tie
  EXPECT_THROW(Shape::polygon_2d({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), std::invalid_argument);
  // too few points, repeated point
  EXPECT_THROW(Shape::polygon_2d({{0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(Shape::polygon_2d({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), std::invalid_argument);
  // a spike folding back on itself
  EXPECT_THROW(Shape::polygon_2d({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), std::invalid_argument);
  try {
    Shape::polygon_2d({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("counter-clockwise"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Shape::polygon_2d({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_THROW(Shape::wedge_2d(1.0, 90.0), std::invalid_argument);
  EXPECT_THROW(Shape::circle_2d(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace floatsph
