#include "coupling/body_shell.h"

#include "sph/neighbor_grid.h"

#include <algorithm>
#include <cmath>

namespace floatsph {

namespace {

// Lattice layout: nodes closer than this to the inside belong to the shell.
Real lattice_threshold(const ShellPlacement& p) { return 1e-6 * p.dp; }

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

void surface_shell(const Shape& shape, const Vec3& com, const ShellPlacement& p, BodyShell& s) {
  const std::vector<SurfacePoint> outer = shape.sample_surface(p.dp);
  for (int l = 0; l < p.layers; ++l) {
    const Real depth = (l + 0.5) * p.dp;
    for (const auto& sp : outer) {
      const Vec3 q = sp.position - depth * sp.normal;
      // Skip points that crossed into the other side of a thin part.
      if (std::abs(shape.signed_distance(q) + depth) > 0.5 * p.dp) continue;
      s.local.push_back(q - com);
      s.normal.push_back(sp.normal);
      s.area.push_back(l == 0 ? sp.area : 0.0);
      s.depth.push_back(depth);
    }
  }
}

void lattice_shell(const Shape& shape, const Vec3& com, const Vec3& c,
                   const Eigen::Quaterniond& R, const ShellPlacement& p, BodyShell& s) {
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
  std::vector<Vec3> shape_points;  // the nodes in shape coordinates
  for (long i = first[0]; i <= last[0]; ++i)
    for (long j = first[1]; j <= last[1]; ++j)
      for (long k = first[2]; k <= last[2]; ++k) {
        Vec3 w = p.lattice_origin + p.dp * Vec3(i + 0.5, j + 0.5, k + 0.5);
        if (p.dimension == 2) w[1] = 0.0;
        const Vec3 q = Rinv * (w - c) + com;
        const Real d = shape.signed_distance(q);
        if (d >= lattice_threshold(p) || d <= -p.layers * p.dp) continue;
        shape_points.push_back(q);
        s.local.push_back(q - com);
        s.normal.push_back(shape.closest_surface_point(q).normal);
        s.area.push_back(0.0);
        s.depth.push_back(std::max(-d, 0.0));
      }
  if (shape_points.empty()) return;
  // Each node stands for the part of the surface nearest to it: a fine
  // sampling of the surface goes to its nearest node, whose area and normal
  // become the patch's vector area sum a_s n_s (norm and direction). The
  // vector areas then close (sum to zero) like the surface itself, so a
  // uniform pressure gives no net force; an equal share per node near the
  // surface would not, the nodes lying unevenly along a staircase.
  const int dim = p.dimension;
  auto flat = [dim](const Vec3& v) { return dim == 2 ? Vec3(v[0], 0.0, v[2]) : v; };
  std::vector<Vec3> vector_area(shape_points.size(), Vec3::Zero());
  const Real radius = 2.0 * p.dp;
  NeighborGrid<3> grid(radius);
  std::vector<Vec<3>> xs;
  for (const auto& q : shape_points) xs.push_back(flat(q));
  grid.build(xs);
  for (const SurfacePoint& sp : shape.sample_surface(0.25 * p.dp)) {
    int best = -1;
    Real best_r2 = 1e300;
    grid.for_each_near_point(flat(sp.position), xs, [&](int j, const Vec<3>&, Real r2) {
      if (r2 < best_r2) best_r2 = r2, best = j;
    });
    if (best < 0) {  // no node within 2 dp (a thin part): search them all
      for (std::size_t j = 0; j < xs.size(); ++j) {
        const Real r2 = (xs[j] - flat(sp.position)).squaredNorm();
        if (r2 < best_r2) best_r2 = r2, best = static_cast<int>(j);
      }
    }
    vector_area[best] += sp.area * sp.normal;
  }
  for (std::size_t j = 0; j < shape_points.size(); ++j) {
    const Real a = vector_area[j].norm();
    if (a == 0.0) continue;
    s.area[j] = a;
    s.normal[j] = vector_area[j] / a;
  }
}

}  // namespace

BodyShell build_shell(const Shape& shape, const Vec3& com, const Vec3& c,
                      const Eigen::Quaterniond& R, const ShellPlacement& p) {
  BodyShell s;
  if (p.layout == ShellLayout::Surface)
    surface_shell(shape, com, p, s);
  else
    lattice_shell(shape, com, c, R, p, s);
  return s;
}

}  // namespace floatsph
