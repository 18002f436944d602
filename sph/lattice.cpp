#include "sph/lattice.h"

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "sph/neighbor_grid.h"

namespace floatsph {
namespace {

constexpr Real kTol = 1e-9;

template <int Dim, class Fn>
void for_each_node(const Lattice<Dim>& lat, const Vec<Dim>& lo, const Vec<Dim>& hi, Fn&& fn) {
  long f[Dim], l[Dim];
  for (int d = 0; d < Dim; ++d) lattice_node_range(lat.origin[d], lat.dp, lo[d], hi[d], f[d], l[d]);
  long i[Dim];
  for (int d = 0; d < Dim; ++d) i[d] = f[d];
  for (int d = 0; d < Dim; ++d)
    if (f[d] > l[d]) return;
  while (true) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = lat.origin[d] + (static_cast<Real>(i[d]) + 0.5) * lat.dp;
    fn(x);
    int d = 0;
    while (d < Dim && ++i[d] > l[d]) i[d] = f[d], ++d;
    if (d == Dim) break;
  }
}

bool inside_polygon(const std::vector<Vec<2>>& poly, const Vec<2>& p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
    const Vec<2>& A = poly[a];
    const Vec<2>& B = poly[b];
    if ((A[1] > p[1]) != (B[1] > p[1])) {
      const Real x = A[0] + (p[1] - A[1]) / (B[1] - A[1]) * (B[0] - A[0]);
      if (p[0] < x) in = !in;
    }
  }
  return in;
}

}  // namespace

template <int Dim>
std::size_t add_fluid_box(ParticleSet<Dim>& ps, const Lattice<Dim>& lat, const Vec<Dim>& lo,
                          const Vec<Dim>& hi, Real rho0, const Vec<Dim>& velocity) {
  const std::size_t before = ps.size();
  const Real m = rho0 * std::pow(lat.dp, Dim);
  for_each_node(lat, lo, hi,
                [&](const Vec<Dim>& x) { ps.add(x, velocity, rho0, m, ParticleKind::Fluid); });
  return ps.size() - before;
}

std::size_t add_fluid_polygon(ParticleSet<2>& ps, const Lattice<2>& lat,
                              const std::vector<Vec<2>>& polygon, Real rho0,
                              const Vec<2>& velocity) {
  Vec<2> lo = polygon[0], hi = polygon[0];
  for (const auto& p : polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const std::size_t before = ps.size();
  const Real m = rho0 * lat.dp * lat.dp;
  for_each_node(lat, lo, hi, [&](const Vec<2>& x) {
    if (inside_polygon(polygon, x)) ps.add(x, velocity, rho0, m, ParticleKind::Fluid);
  });
  return ps.size() - before;
}

template <int Dim>
std::size_t add_tank_walls(ParticleSet<Dim>& ps, const Lattice<Dim>& lat, const Vec<Dim>& lo,
                           const Vec<Dim>& hi, int layers, bool open_top, Real rho0) {
  const std::size_t before = ps.size();
  const Real m = rho0 * std::pow(lat.dp, Dim);
  const Real pad = layers * lat.dp;
  Vec<Dim> outer_lo = lo - Vec<Dim>::Constant(pad);
  Vec<Dim> outer_hi = hi + Vec<Dim>::Constant(pad);
  constexpr int up = vertical_axis<Dim>();
  if (open_top) outer_hi[up] = hi[up];
  // Wall nodes sit on the lattice offset so that the interior faces lie
  // half a spacing from the first layer, like the fluid nodes.
  for_each_node(lat, outer_lo, outer_hi, [&](const Vec<Dim>& x) {
    bool inside = true;
    // A node on an interior face (within round-off) belongs to the fluid side.
    for (int d = 0; d < Dim; ++d) inside = inside && x[d] > lo[d] - kTol && x[d] < hi[d] + kTol;
    if (inside) return;
    // Outward normal: towards the nearest interior face, summed at corners.
    Vec<Dim> n = Vec<Dim>::Zero();
    for (int d = 0; d < Dim; ++d) {
      if (x[d] < lo[d]) n[d] = -1.0;
      if (x[d] > hi[d]) n[d] = 1.0;
    }
    // The normal of the solid points into the fluid.
    ps.add(x, Vec<Dim>::Zero(), rho0, m, ParticleKind::Wall, -1, Vec<Dim>(-n.normalized()));
  });
  return ps.size() - before;
}

std::size_t add_polyline_wall(ParticleSet<2>& ps, const std::vector<Vec<2>>& points, Real dp,
                              int layers, Real rho0) {
  const std::size_t before = ps.size();
  const Real m = rho0 * dp * dp;
  for (std::size_t s = 0; s + 1 < points.size(); ++s) {
    const Vec<2> a = points[s], b = points[s + 1];
    const Real len = (b - a).norm();
    if (len <= 0.0) continue;
    const Vec<2> t = (b - a) / len;
    const Vec<2> right(t[1], -t[0]);
    const int count = std::max(1, static_cast<int>(std::round(len / dp)));
    const bool last = s + 2 == points.size();
    for (int k = 0; k < count + (last ? 1 : 0); ++k) {
      const Vec<2> x = a + (len * k / count) * t;
      for (int l = 0; l < layers; ++l)
        ps.add(x + (l * dp) * right, Vec<2>::Zero(), rho0, m, ParticleKind::Wall, -1, -right);
    }
  }
  return ps.size() - before;
}

template <int Dim>
std::size_t remove_fluid_near_boundary(ParticleSet<Dim>& ps, Real clearance) {
  NeighborGrid<Dim> grid(clearance);
  grid.build(ps.position);
  std::vector<int> keep;
  keep.reserve(ps.size());
  for (int i = 0; i < static_cast<int>(ps.size()); ++i) {
    bool near = false;
    if (ps.kind[i] == ParticleKind::Fluid)
      grid.for_each_neighbor(i, ps.position, [&](int j, const Vec<Dim>&, Real) {
        near = near || is_boundary(ps.kind[j]);
      });
    if (!near) keep.push_back(i);
  }
  const std::size_t removed = ps.size() - keep.size();
  if (removed == 0) return 0;
  ps.keep(keep);
  return removed;
}

template <int Dim>
void set_hydrostatic_density(ParticleSet<Dim>& ps, const TaitEquationOfState& eos,
                             const Vec<Dim>& gravity, Real dp) {
  constexpr int up = vertical_axis<Dim>();
  const Real g = -gravity[up];
  if (g <= 0.0) return;
  // Free surface of each lattice column: the top fluid particle + dp/2.
  using Key = std::array<long, 2>;
  std::map<Key, Real> surface;
  // Keys at half-spacing resolution: lattice columns (i + 1/2) dp apart by
  // 2, never on a rounding tie; neighbouring columns are searched below.
  auto key_of = [&](const Vec<Dim>& x) {
    Key k{std::lround(x[0] / (0.5 * dp)), 0};
    if constexpr (Dim == 3) k[1] = std::lround(x[1] / (0.5 * dp));
    return k;
  };
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    const Key k = key_of(ps.position[i]);
    const Real top = ps.position[i][up] + 0.5 * dp;
    auto it = surface.find(k);
    if (it == surface.end() || it->second < top) surface[k] = top;
  }
  for (std::size_t i = 0; i < ps.size(); ++i) {
    Key k = key_of(ps.position[i]);
    auto it = surface.find(k);
    // Wall particles beside the fluid take the surface of the nearest column.
    for (long off = 1; it == surface.end() && off <= 16; ++off) {
      for (long sx : {-off, off}) {
        Key k2 = k;
        k2[0] += sx;
        it = surface.find(k2);
        if (it != surface.end()) break;
        if constexpr (Dim == 3) {
          for (long sy : {-off, off}) {
            Key k3 = k;
            k3[1] += sy;
            it = surface.find(k3);
            if (it != surface.end()) break;
            Key k4 = k2;
            k4[1] += sy;
            it = surface.find(k4);
            if (it != surface.end()) break;
          }
          if (it != surface.end()) break;
        }
      }
    }
    if (it == surface.end()) continue;
    const Real depth = it->second - ps.position[i][up];
    if (depth <= 0.0) continue;
    ps.density[i] = eos.density(eos.rho0 * g * depth);
  }
}

template std::size_t add_fluid_box<2>(ParticleSet<2>&, const Lattice<2>&, const Vec<2>&,
                                      const Vec<2>&, Real, const Vec<2>&);
template std::size_t add_fluid_box<3>(ParticleSet<3>&, const Lattice<3>&, const Vec<3>&,
                                      const Vec<3>&, Real, const Vec<3>&);
template std::size_t add_tank_walls<2>(ParticleSet<2>&, const Lattice<2>&, const Vec<2>&,
                                       const Vec<2>&, int, bool, Real);
template std::size_t add_tank_walls<3>(ParticleSet<3>&, const Lattice<3>&, const Vec<3>&,
                                       const Vec<3>&, int, bool, Real);
template std::size_t remove_fluid_near_boundary<2>(ParticleSet<2>&, Real);
template std::size_t remove_fluid_near_boundary<3>(ParticleSet<3>&, Real);
template void set_hydrostatic_density<2>(ParticleSet<2>&, const TaitEquationOfState&,
                                         const Vec<2>&, Real);
template void set_hydrostatic_density<3>(ParticleSet<3>&, const TaitEquationOfState&,
                                         const Vec<3>&, Real);

}  // namespace floatsph
