#include "bodies/polygon_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace floatsph {
namespace {

std::size_t next(std::size_t i, std::size_t n) {
  return (i + 1) % n;
}

// Signed orientation of (a, b, c) with a tolerance relative to the edge size.
int orientation(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, Real scale2) {
  const Real cr = cross_2d(a, b, c);
  const Real tol = 1e-14 * scale2;
  if (cr > tol) return 1;
  if (cr < -tol) return -1;
  return 0;
}

bool on_segment(const Vec<2>& a, const Vec<2>& b, const Vec<2>& p) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
         std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

bool segments_intersect(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, const Vec<2>& d,
                        Real scale2) {
  const int o1 = orientation(a, b, c, scale2);
  const int o2 = orientation(a, b, d, scale2);
  const int o3 = orientation(c, d, a, scale2);
  const int o4 = orientation(c, d, b, scale2);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

}  // namespace

Real polygon_signed_area(const Polygon2& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return 0;
  const Vec<2> o = poly[0];
  Real twice = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2> a = poly[i] - o;
    const Vec<2> b = poly[next(i, n)] - o;
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * twice;
}

PolygonMoments polygon_moments(const Polygon2& poly) {
  // Shoelace formulae for area, first and second moments of a polygon,
  // evaluated about the vertex mean to limit cancellation.
  const std::size_t n = poly.size();
  Vec<2> o = Vec<2>::Zero();
  for (const auto& v : poly) o += v;
  o /= static_cast<Real>(n);
  Real a2 = 0, mx = 0, mz = 0, ixx = 0, izz = 0, ixz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2> p = poly[i] - o;
    const Vec<2> q = poly[next(i, n)] - o;
    const Real c = p[0] * q[1] - q[0] * p[1];
    a2 += c;
    mx += (p[0] + q[0]) * c;
    mz += (p[1] + q[1]) * c;
    ixx += (p[0] * p[0] + p[0] * q[0] + q[0] * q[0]) * c;
    izz += (p[1] * p[1] + p[1] * q[1] + q[1] * q[1]) * c;
    ixz += (p[0] * q[1] + 2.0 * p[0] * p[1] + 2.0 * q[0] * q[1] + q[0] * p[1]) * c;
  }
  PolygonMoments m;
  m.area = 0.5 * a2;
  const Real cx = mx / (3.0 * a2);
  const Real cz = mz / (3.0 * a2);
  m.centroid = o + Vec<2>(cx, cz);
  m.sxx = ixx / 12.0 - m.area * cx * cx;
  m.szz = izz / 12.0 - m.area * cz * cz;
  m.sxz = ixz / 24.0 - m.area * cx * cz;
  return m;
}

Real polygon_perimeter(const Polygon2& poly) {
  Real len = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
    len += (poly[next(i, poly.size())] - poly[i]).norm();
  return len;
}

void validate_polygon(const Polygon2& poly, const char* what) {
  const std::size_t n = poly.size();
  if (n < 3) {
    std::ostringstream msg;
    msg << what << ": needs at least 3 points, got " << n;
    throw std::invalid_argument(msg.str());
  }
  Real extent = 0;
  for (const auto& v : poly) {
    if (!v.allFinite()) throw std::invalid_argument(std::string(what) + ": non-finite point");
    extent = std::max(extent, (v - poly[0]).norm());
  }
  const Real scale2 = extent * extent;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if ((poly[i] - poly[j]).norm() <= 1e-12 * extent) {
        std::ostringstream msg;
        msg << what << ": points " << i << " and " << j << " coincide";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i1 = next(i, n);
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::size_t j1 = next(j, n);
      if (j == i1 || j1 == i) {
        // Adjacent edges share one vertex; they must not fold back on each other.
        const Vec<2>& shared = (j == i1) ? poly[i1] : poly[i];
        const Vec<2>& u = (j == i1) ? poly[i] : poly[i1];
        const Vec<2>& w = (j == i1) ? poly[j1] : poly[j];
        if (orientation(shared, u, w, scale2) == 0 && (u - shared).dot(w - shared) > 0) {
          std::ostringstream msg;
          msg << what << ": edges " << i << " and " << j << " overlap (the outline folds back)";
          throw std::invalid_argument(msg.str());
        }
        continue;
      }
      if (segments_intersect(poly[i], poly[i1], poly[j], poly[j1], scale2)) {
        std::ostringstream msg;
        msg << what << ": not simple, edges " << i << " and " << j << " intersect";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  const Real area = polygon_signed_area(poly);
  if (!(area > 0)) {
    std::ostringstream msg;
    msg << what << ": points must go counter-clockwise in the x-z plane (x right, z up); "
        << "signed area is " << area;
    throw std::invalid_argument(msg.str());
  }
}

bool polygon_contains(const Polygon2& poly, const Vec<2>& p) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2>& a = poly[i];
    const Vec<2>& b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      const Real x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (p[0] < x) inside = !inside;
    }
  }
  return inside;
}

Vec<2> polygon_edge_normal(const Polygon2& poly, std::size_t i) {
  const Vec<2> e = poly[next(i, poly.size())] - poly[i];
  return Vec<2>(e[1], -e[0]).normalized();
}

PolygonClosest polygon_closest(const Polygon2& poly, const Vec<2>& p) {
  const std::size_t n = poly.size();
  Real best = std::numeric_limits<Real>::infinity();
  std::size_t best_edge = 0;
  Real best_t = 0;
  Vec<2> best_point = poly[0];
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = poly[i];
    const Vec<2> e = poly[next(i, n)] - a;
    Real t = (p - a).dot(e) / e.squaredNorm();
    t = std::clamp(t, Real(0), Real(1));
    const Vec<2> q = (t == 1) ? poly[next(i, n)] : Vec<2>(a + t * e);
    const Real d2 = (p - q).squaredNorm();
    if (d2 < best) {
      best = d2;
      best_edge = i;
      best_t = t;
      best_point = q;
    }
  }
  PolygonClosest c;
  c.point = best_point;
  const bool inside = polygon_contains(poly, p);
  const Real dist = std::sqrt(best);
  c.distance = inside ? -dist : dist;
  if (best_t > 0 && best_t < 1) {
    c.normal = polygon_edge_normal(poly, best_edge);
  } else {
    // Closest point is a vertex.
    const std::size_t v = (best_t == 0) ? best_edge : next(best_edge, n);
    const Vec<2> d = p - poly[v];
    const Real len = d.norm();
    const Real size = (poly[next(v, n)] - poly[v]).norm();
    if (len > 1e-12 * size) {
      c.normal = inside ? Vec<2>(-d / len) : Vec<2>(d / len);
    } else {
      // On the corner itself: bisector of the two edge normals.
      const std::size_t prev = (v + n - 1) % n;
      c.normal = (polygon_edge_normal(poly, prev) + polygon_edge_normal(poly, v)).normalized();
    }
  }
  return c;
}

bool polygon_is_convex(const Polygon2& poly) {
  const std::size_t n = poly.size();
  Real extent = 0;
  for (const auto& v : poly) extent = std::max(extent, (v - poly[0]).norm());
  for (std::size_t i = 0; i < n; ++i) {
    if (orientation(poly[i], poly[next(i, n)], poly[next(next(i, n), n)], extent * extent) < 0) {
      return false;
    }
  }
  return true;
}

}  // namespace floatsph
