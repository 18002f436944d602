// The fluid pressure extrapolated to a point x_s of a solid, by Adami, Hu &
// Adams (2012), J. Comput. Phys. 231:7057, eq. 27:
//   p_s = (sum_f p_f W_sf + (g - a_s) . sum_f rho_f r_sf W_sf) / sum_f W_sf,
// r_sf = x_s - x_f, over the fluid particles f within the kernel support,
// a_s the solid's acceleration at x_s. One routine for both of its users:
// the Adami boundary (wall and shell particles, sph/boundary_treatment.h)
// and pressure integration (surface points of body shells, evaluated in the
// force pass on the solver's grid).
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "sph/neighbor_grid.h"
#include "sph/particle_set.h"
#include "sph/surface_samples.h"

namespace floatsph {

// p_s at x_s with g_minus_a = g - a_s; nullopt when no fluid particle lies
// within the support. `grid` must be built on ps.position, whose fluid
// pressures must be set.
template <int Dim, class Kernel>
std::optional<Real> extrapolated_wall_pressure(const ParticleSet<Dim>& ps,
                                               const NeighborGrid<Dim>& grid, const Kernel& kernel,
                                               const Vec<Dim>& x_s, const Vec<Dim>& g_minus_a) {
  Real sum_w = 0.0, sum_p = 0.0;
  Vec<Dim> sum_rho_r = Vec<Dim>::Zero();
  grid.for_each_near_point(x_s, ps.position, [&](int f, const Vec<Dim>& r, Real r2) {
    if (ps.kind[f] != ParticleKind::Fluid) return;
    const Real W = kernel.W(std::sqrt(r2));
    sum_w += W;
    sum_p += ps.pressure[f] * W;
    sum_rho_r += (ps.density[f] * W) * r;
  });
  if (!(sum_w > 0.0)) return std::nullopt;
  return (sum_p + g_minus_a.dot(sum_rho_r)) / sum_w;
}

// p_s at every surface sample (0 where no fluid is within the support).
template <int Dim, class Kernel>
void extrapolate_to_surface_samples(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
                                    const Kernel& kernel, const Vec<Dim>& gravity,
                                    const SurfaceSamples<Dim>& samples, std::vector<Real>& out) {
  const int n = static_cast<int>(samples.size());
  out.assign(n, 0.0);
#pragma omp parallel for schedule(static) if (n > 256)
  for (int k = 0; k < n; ++k) {
    const Vec<Dim> g_minus_a = gravity - samples.acceleration[k];
    out[k] =
        extrapolated_wall_pressure(ps, grid, kernel, samples.position[k], g_minus_a).value_or(0.0);
  }
}

}  // namespace floatsph
