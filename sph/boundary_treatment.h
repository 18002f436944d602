// Boundary treatments: how wall and body-shell particles get their pressure.
// Both feed the same pair loop; they differ only in this per-step pass.
#pragma once

#include "sph/equation_of_state.h"
#include "sph/neighbor_grid.h"
#include "sph/pair_loop.h"
#include "sph/particle_set.h"
#include "sph/scheme_options.h"

namespace floatsph {

// Crespo, Gomez-Gesteira & Dalrymple (2007): boundary particles carry a
// density integrated with the continuity equation and a pressure from the
// equation of state. Their density is kept at or above rho0 so that a wall
// never pulls the fluid (as DualSPHysics does).
struct DynamicBoundary {
  static constexpr bool integrates_density = true;
  template <int Dim, class Kernel>
  void update(ParticleSet<Dim>& ps, const NeighborGrid<Dim>&, const Kernel&,
              const TaitEquationOfState& eos, const Vec<Dim>&) const {
    const int n = static_cast<int>(ps.size());
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
      if (is_boundary(ps.kind[i])) ps.pressure[i] = eos.pressure(ps.density[i]);
  }
};

// Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057: wall pressure
// extrapolated from the fluid, p_w = (sum p_f W + (g - a_w) . sum rho_f r_wf W) / sum W,
// density from the inverse equation of state.
struct AdamiBoundary {
  static constexpr bool integrates_density = false;
  template <int Dim, class Kernel>
  void update(ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid, const Kernel& kernel,
              const TaitEquationOfState& eos, const Vec<Dim>& gravity) const {
    const int n = static_cast<int>(ps.size());
    const Real p_min = -0.9 * eos.B();
#pragma omp parallel for schedule(static, 256)
    for (int w = 0; w < n; ++w) {
      if (!is_boundary(ps.kind[w])) continue;
      Real sum_w = 0.0, sum_p = 0.0;
      Vec<Dim> sum_rho_r = Vec<Dim>::Zero();
      grid.for_each_neighbor(w, ps.position, [&](int f, const Vec<Dim>& r, Real r2) {
        if (ps.kind[f] != ParticleKind::Fluid) return;
        const Real W = kernel.W(std::sqrt(r2));
        sum_w += W;
        sum_p += ps.pressure[f] * W;
        sum_rho_r += (ps.density[f] * W) * r;
      });
      if (sum_w > 0.0) {
        const Real p = (sum_p + (gravity - ps.boundary_acceleration[w]).dot(sum_rho_r)) / sum_w;
        ps.pressure[w] = std::max(p, p_min);
      } else {
        ps.pressure[w] = 0.0;
      }
      ps.density[w] = eos.density(ps.pressure[w]);
    }
  }
};

}  // namespace floatsph
