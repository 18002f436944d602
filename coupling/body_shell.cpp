#include "coupling/body_shell.h"

#include <algorithm>
#include <cmath>
#include <utility>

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
  const std::size_t count = std::min(near.size(), static_cast<std::size_t>(std::llround(volume)));
  // Smallest distance first; equal distances (to 1e-9 dp) in an order that
  // alternates along the row (bit-reversed rank), not one end of it first.
  auto level = [&](std::size_t i) { return std::llround(d[i] / (1e-9 * p.dp)); };
  std::stable_sort(near.begin(), near.end(),
                   [&](std::size_t a, std::size_t b) { return level(a) < level(b); });
  for (std::size_t lo = 0; lo < near.size();) {
    std::size_t hi = lo;
    while (hi < near.size() && level(near[hi]) == level(near[lo])) ++hi;
    if (hi - lo > 2 && lo < count && hi > count) {
      // Only the tie group cut by `count` matters: spread its removals.
      std::vector<std::size_t> group(near.begin() + lo, near.begin() + hi);
      std::vector<std::pair<unsigned, std::size_t>> keyed;
      for (std::size_t r = 0; r < group.size(); ++r) {
        unsigned x = static_cast<unsigned>(r), rev = 0;
        for (int bit = 0; bit < 32; ++bit) rev = (rev << 1) | ((x >> bit) & 1u);
        keyed.push_back({rev, group[r]});
      }
      std::sort(keyed.begin(), keyed.end());
      for (std::size_t r = 0; r < keyed.size(); ++r) near[lo + r] = keyed[r].second;
    }
    lo = hi;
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
  std::vector<std::size_t> outer;
  for (long i = first[0]; i <= last[0]; ++i)
    for (long j = first[1]; j <= last[1]; ++j)
      for (long k = first[2]; k <= last[2]; ++k) {
        Vec3 w = p.lattice_origin + p.dp * Vec3(i + 0.5, j + 0.5, k + 0.5);
        if (p.dimension == 2) w[1] = 0.0;
        const Vec3 q = Rinv * (w - c) + com;
        const Real d = shape.signed_distance(q);
        if (d >= lattice_threshold(p) || d <= -p.layers * p.dp) continue;
        if (d > -p.dp) outer.push_back(s.local.size());
        s.local.push_back(q - com);
        s.normal.push_back(shape.closest_surface_point(q).normal);
        s.area.push_back(0.0);
        s.depth.push_back(std::max(-d, 0.0));
      }
  // The outer nodes share the surface equally.
  const Real share = outer.empty() ? 0.0 : shape.surface_measure() / outer.size();
  for (std::size_t o : outer) s.area[o] = share;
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
