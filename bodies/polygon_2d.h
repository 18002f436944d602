// Geometry of simple polygons in the x-z plane. A Vec<2> holds (x, z);
// counter-clockwise means counter-clockwise with x right and z up.
#pragma once

#include <vector>

#include "sph/real.h"

namespace floatsph {

using Polygon2 = std::vector<Vec<2>>;

// Area, centroid and second moments of area about the centroid
// (sxx = integral of x'^2 dA, szz = of z'^2, sxz = of x' z').
struct PolygonMoments {
  Real area = 0;
  Vec<2> centroid = Vec<2>::Zero();
  Real sxx = 0;
  Real szz = 0;
  Real sxz = 0;
};

// Closest boundary point of a polygon to a query point.
struct PolygonClosest {
  Vec<2> point = Vec<2>::Zero();
  Vec<2> normal = Vec<2>::Zero();  // outward unit normal at point
  Real distance = 0;               // signed: negative inside
};

// Shoelace signed area (positive for counter-clockwise vertices).
Real polygon_signed_area(const Polygon2& poly);

// Shoelace area, centroid and second moments (Green's theorem on each edge).
PolygonMoments polygon_moments(const Polygon2& poly);

Real polygon_perimeter(const Polygon2& poly);

// Throws std::invalid_argument unless poly has at least 3 vertices, no
// repeated vertex, no self-intersection and counter-clockwise order.
void validate_polygon(const Polygon2& poly, const char* what = "polygon");

// Crossing-number inside test (boundary points may go either way).
bool polygon_contains(const Polygon2& poly, const Vec<2>& p);

// Exact closest boundary point, outward normal and signed distance.
PolygonClosest polygon_closest(const Polygon2& poly, const Vec<2>& p);

// Outward unit normal of edge i (from vertex i to vertex i+1) of a
// counter-clockwise polygon.
Vec<2> polygon_edge_normal(const Polygon2& poly, std::size_t i);

// True when every turn is to the left (collinear vertices allowed).
bool polygon_is_convex(const Polygon2& poly);

// z-component of (b - a) x (c - a): positive when a, b, c turn left.
inline Real cross_2d(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

}  // namespace floatsph
