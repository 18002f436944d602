#include "coupling/body_shell.h"

#include <algorithm>
#include <cmath>

#include "sph/neighbor_grid.h"

namespace floatsph {

namespace {

// Lattice layout: nodes closer than this to the inside belong to the shell.
Real lattice_threshold(const ShellPlacement& p) {
  return 1e-6 * p.dp;
}

}  // namespace

std::vector<char> displaced_fluid(const std::vector<Real>& d, const ShellPlacement& p) {
  const std::size_t n = d.size();
  std::vector<char> out(n, 0);
  if (p.layout == ShellLayout::Lattice) {
    for (std::size_t i = 0; i < n; ++i) out[i] = d[i] < lattice_threshold(p);
    return out;
  }
  Real volume = 0.0;  // in node volumes dp^Dim
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < n; ++i) {
    const Real f = std::clamp(0.5 - d[i] / p.dp, 0.0, 1.0);
    volume += f;
    if (f > 0.0) near.push_back(i);
  }
  // Remove the nodes below a distance threshold, the one whose count comes
  // closest to the volume: nodes at equal distance (to 1e-9 dp; a face on a
  // row of nodes, a body placed symmetrically on the lattice) go together,
  // so that the cleared region keeps the symmetry of the body.
  auto level = [&](std::size_t i) { return std::llround(d[i] / (1e-9 * p.dp)); };
  std::sort(near.begin(), near.end(), [&](std::size_t a, std::size_t b) {
    return level(a) < level(b) || (level(a) == level(b) && a < b);
  });
  std::size_t count = 0;
  Real best = volume;  // removing nothing
  for (std::size_t k = 0; k < near.size(); ++k) {
    const bool group_end = k + 1 == near.size() || level(near[k + 1]) != level(near[k]);
    if (!group_end) continue;
    const Real err = std::abs(static_cast<Real>(k + 1) - volume);
    if (err < best) best = err, count = k + 1;
  }
  for (std::size_t k = 0; k < count; ++k) out[near[k]] = 1;
  return out;
}

namespace {

// How deep along the inward normal of `sp` (up to `depth`) sp stays the
// nearest surface point: where the ray meets the medial axis (the middle of
// a part thinner than 2 depth, the bisector of a corner). Along the ray
// sd(x) + s >= 0, with equality up to that depth and not beyond.
Real depth_reached(const Shape& shape, const SurfacePoint& sp, Real depth, Real dp) {
  const Real tol = 1e-9 * dp;
  auto nearest = [&](Real s) {
    return shape.signed_distance(sp.position - s * sp.normal) + s <= tol;
  };
  if (nearest(depth)) return depth;
  Real lo = 0.0, hi = depth;
  for (int it = 0; it < 40; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (nearest(mid) ? lo : hi) = mid;
  }
  return lo;
}

void surface_shell(const Shape& shape, const Vec3& com, const ShellPlacement& p, BodyShell& s) {
  const std::vector<SurfacePoint> outer = shape.sample_surface(p.dp);
  std::vector<Vec3> points, normals;
  int regular = 0;  // points within dp/2 of their layer's depth
  for (int l = 0; l < p.layers; ++l) {
    const Real depth = (l + 0.5) * p.dp;
    for (const auto& sp : outer) {
      Vec3 q = sp.position - depth * sp.normal;
      // A point that crossed into the other side of a thin part, or far past
      // a corner's bisector, goes back along its normal to the medial axis:
      // the particles then fill a thin part and reach into an acute corner
      // (dropped, a 30 deg wedge's shell ended 1.5 dp short of its top
      // corners at coarse dp). Where the part is thick it lands on a point
      // of a shallower layer and is merged below.
      if (std::abs(shape.signed_distance(q) + depth) > 0.5 * p.dp)
        q = sp.position - depth_reached(shape, sp, depth, p.dp) * sp.normal;
      else
        ++regular;
      points.push_back(q);
      normals.push_back(sp.normal);
    }
  }
  // A body with no point at its layer's depth (a circle under dp/4 in
  // radius) is too small for dp: its shell stays empty (the caller's error),
  // rather than a particle or two on its medial axis.
  if (regular == 0) return;
  // Two faces meeting at an edge put points at one place (the layers of a
  // box's faces cross there), and inner layers crowd near corners and on
  // small curved bodies (the same number of points on a smaller offset
  // surface): keep the first (outer layers first) of any points closer than
  // dp/2, so that each particle's mass rho0 dp^Dim stands for about its
  // share of the shell's volume. A point is dropped only for a KEPT point
  // nearby: checked against every earlier point, a ring whose points are
  // under dp/2 apart lost all but one (a circle 6 dp across kept 1 of the
  // 19 points of its layer at 1.5 dp, and fluid got through the outer one).
  const Real merge = 0.5 * p.dp;
  NeighborGrid<3> grid(merge);
  grid.build(points);
  std::vector<char> kept(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool duplicate = false;
    grid.for_each_near_point(points[i], points, [&](int j, const Vec<3>&, Real) {
      if (static_cast<std::size_t>(j) < i && kept[j]) duplicate = true;
    });
    if (duplicate) continue;
    kept[i] = 1;
    s.local.push_back(points[i] - com);
    s.normal.push_back(normals[i]);
  }
}

void lattice_shell(const Shape& shape, const Vec3& com, const Vec3& c, const Eigen::Quaterniond& R,
                   const ShellPlacement& p, BodyShell& s) {
  const BoundingBox bb = shape.bounding_box();
  // World bounding box of the rotated shape.
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? bb.max[0] : bb.min[0], (k & 2) ? bb.max[1] : bb.min[1],
                      (k & 4) ? bb.max[2] : bb.min[2]);
    const Vec3 w = c + R * (corner - com);
    lo = lo.cwiseMin(w), hi = hi.cwiseMax(w);
  }
  const Eigen::Quaterniond Rinv = R.conjugate();
  long first[3], last[3];
  for (int d = 0; d < 3; ++d) {
    first[d] = static_cast<long>(std::floor((lo[d] - p.lattice_origin[d]) / p.dp - 0.5)) - 1;
    last[d] = static_cast<long>(std::ceil((hi[d] - p.lattice_origin[d]) / p.dp - 0.5)) + 1;
  }
  if (p.dimension == 2) first[1] = last[1] = 0;
  for (long i = first[0]; i <= last[0]; ++i)
    for (long j = first[1]; j <= last[1]; ++j)
      for (long k = first[2]; k <= last[2]; ++k) {
        Vec3 w = p.lattice_origin + p.dp * Vec3(i + 0.5, j + 0.5, k + 0.5);
        if (p.dimension == 2) w[1] = 0.0;
        const Vec3 q = Rinv * (w - c) + com;
        const Real d = shape.signed_distance(q);
        if (d >= lattice_threshold(p) || d <= -p.layers * p.dp) continue;
        s.local.push_back(q - com);
        s.normal.push_back(shape.closest_surface_point(q).normal);
      }
}

}  // namespace

namespace {

Real deepest_inside(const Shape& shape, Real dp) {
  // Per axis: dp/4, finer across a part thinner than 2 dp, at most 65 points;
  // the grid is centred on the bounding box, so a plate's mid-plane is on it.
  const BoundingBox box = shape.bounding_box();
  const Vec3 mid = 0.5 * (box.min + box.max), extent = box.max - box.min;
  Real step[3];
  int half[3];
  for (int d = 0; d < 3; ++d) {
    step[d] = std::max(extent[d] / 64.0, std::min(0.25 * dp, extent[d] / 8.0));
    half[d] =
        (shape.is_2d() && d == 1) ? 0 : static_cast<int>(std::ceil(0.5 * extent[d] / step[d]));
  }
  Real deepest = 0;
  for (int i = -half[0]; i <= half[0]; ++i)
    for (int j = -half[1]; j <= half[1]; ++j)
      for (int k = -half[2]; k <= half[2]; ++k) {
        const Vec3 x(mid[0] + i * step[0], (shape.is_2d() ? 0.0 : mid[1] + j * step[1]),
                     mid[2] + k * step[2]);
        deepest = std::max(deepest, -shape.signed_distance(x));
      }
  return deepest;
}

Real farthest_corner(const Shape& shape, const Vec3& com) {
  const BoundingBox box = shape.bounding_box();
  Real reach = 0;
  for (int k = 0; k < 8; ++k) {
    Vec3 corner((k & 1) ? box.max[0] : box.min[0], (k & 2) ? box.max[1] : box.min[1],
                (k & 4) ? box.max[2] : box.min[2]);
    if (shape.is_2d()) corner[1] = com[1];  // a 2D shape's unit depth is not an extent
    reach = std::max(reach, (corner - com).norm());
  }
  return reach;
}

}  // namespace

BodyShell build_shell(const Shape& shape, const Vec3& com, const Vec3& c,
                      const Eigen::Quaterniond& R, const ShellPlacement& p) {
  BodyShell s;
  s.shape = shape;
  s.shape_com = com;
  s.inner_depth = deepest_inside(shape, p.dp);
  s.reach = farthest_corner(shape, com);
  switch (p.layout) {
    case ShellLayout::Surface:
      surface_shell(shape, com, p, s);
      break;
    case ShellLayout::Lattice:
      lattice_shell(shape, com, c, R, p, s);
      break;
  }
  // Surface elements. A closed surface has sum a n = 0; the sampling of a
  // curved surface (a sphere's) closes only to ~1e-4 of its area, which a
  // uniform pressure would turn into a net force: the residual is shared
  // out in proportion to the areas (a relative change of that order).
  const std::vector<SurfacePoint> samples = shape.sample_surface(p.dp);
  Vec3 residual = Vec3::Zero();
  Real total = 0.0;
  for (const SurfacePoint& sp : samples) residual += sp.area * sp.normal, total += sp.area;
  for (const SurfacePoint& sp : samples) {
    const Vec3 an = sp.area * sp.normal - (sp.area / total) * residual;
    s.surface_point.push_back(sp.position - com);
    s.surface_area.push_back(an.norm());
    s.surface_normal.push_back(an.normalized());
  }
  return s;
}

}  // namespace floatsph
