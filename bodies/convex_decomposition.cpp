#include "bodies/convex_decomposition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace floatsph {
namespace {

Real extent_squared(const Polygon2& poly) {
  Real e = 0;
  for (const auto& v : poly) e = std::max(e, (v - poly[0]).squaredNorm());
  return e;
}

// Indices of the vertices that are not collinear with their neighbours.
std::vector<std::size_t> corner_indices(const Polygon2& poly) {
  const std::size_t n = poly.size();
  const Real tol = 1e-14 * extent_squared(poly);
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = poly[(i + n - 1) % n];
    const Vec<2>& c = poly[(i + 1) % n];
    if (std::abs(cross_2d(a, poly[i], c)) > tol) idx.push_back(i);
  }
  return idx;
}

bool in_triangle(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, const Vec<2>& p, Real tol) {
  return cross_2d(a, b, p) >= -tol && cross_2d(b, c, p) >= -tol && cross_2d(c, a, p) >= -tol;
}

Polygon2 gather(const Polygon2& poly, const std::vector<std::size_t>& idx) {
  Polygon2 out;
  out.reserve(idx.size());
  for (auto i : idx) out.push_back(poly[i]);
  return out;
}

// Union of two convex pieces that share the directed edge u->v (in a) and v->u (in b).
bool try_merge(const Polygon2& poly, const std::vector<std::size_t>& a,
               const std::vector<std::size_t>& b, std::vector<std::size_t>& merged) {
  const std::size_t na = a.size(), nb = b.size();
  for (std::size_t i = 0; i < na; ++i) {
    const std::size_t u = a[i], v = a[(i + 1) % na];
    for (std::size_t j = 0; j < nb; ++j) {
      if (b[j] != v || b[(j + 1) % nb] != u) continue;
      merged.clear();
      // a from v around to u, then b from after u around to before v.
      for (std::size_t k = 0; k < na; ++k) merged.push_back(a[(i + 1 + k) % na]);
      for (std::size_t k = 2; k < nb; ++k) merged.push_back(b[(j + k) % nb]);
      return polygon_is_convex(gather(poly, merged));
    }
  }
  return false;
}

}  // namespace

std::vector<std::array<std::size_t, 3>> triangulate_polygon(const Polygon2& poly) {
  std::vector<std::size_t> idx = corner_indices(poly);
  const Real tol = 1e-14 * extent_squared(poly);
  std::vector<std::array<std::size_t, 3>> tris;
  while (idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      const std::size_t ia = idx[(k + m - 1) % m], ib = idx[k], ic = idx[(k + 1) % m];
      const Vec<2>&a = poly[ia], &b = poly[ib], &c = poly[ic];
      if (cross_2d(a, b, c) <= tol) continue;  // reflex or flat corner
      bool ear = true;
      for (std::size_t q = 0; q < m && ear; ++q) {
        const std::size_t iq = idx[q];
        if (iq == ia || iq == ib || iq == ic) continue;
        if (in_triangle(a, b, c, poly[iq], tol)) ear = false;
      }
      if (!ear) continue;
      tris.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) throw std::logic_error("triangulate_polygon: no ear found (polygon not simple?)");
  }
  if (idx.size() == 3) tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

std::vector<Polygon2> convex_decomposition(const Polygon2& poly) {
  const std::vector<std::size_t> corners = corner_indices(poly);
  if (polygon_is_convex(poly)) return {gather(poly, corners)};
  std::vector<std::vector<std::size_t>> pieces;
  for (const auto& t : triangulate_polygon(poly)) pieces.push_back({t[0], t[1], t[2]});
  bool merged_any = true;
  std::vector<std::size_t> merged;
  while (merged_any) {
    merged_any = false;
    for (std::size_t i = 0; i < pieces.size() && !merged_any; ++i) {
      for (std::size_t j = i + 1; j < pieces.size() && !merged_any; ++j) {
        if (try_merge(poly, pieces[i], pieces[j], merged)) {
          pieces[i] = merged;
          pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(j));
          merged_any = true;
        }
      }
    }
  }
  std::vector<Polygon2> out;
  for (const auto& p : pieces) out.push_back(gather(poly, p));
  return out;
}

}  // namespace floatsph
