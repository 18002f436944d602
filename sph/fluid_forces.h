// The WCSPH right-hand side (seed paper eqs. 1-2) for one choice of kernel,
// viscosity and density diffusion, fixed at compile time.
//   dv_a/dt   = -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2 + Pi_ab) grad_a W_ab + visc + g
//   drho_a/dt =  sum_b m_b v_ab . grad_a W_ab + diffusion
// Fluid particles gather from all neighbours; boundary particles gather from
// fluid neighbours only (their density rate with DBC, and for body shells the
// fluid force, the exact negative of what they exert on the fluid).
#pragma once

#include <cmath>
#include <vector>

#include "sph/boundary_treatment.h"
#include "sph/density_diffusion.h"
#include "sph/equation_of_state.h"
#include "sph/force_model.h"
#include "sph/pair_loop.h"
#include "sph/viscosity.h"
#include "sph/wall_pressure.h"

namespace floatsph {

template <int Dim, class Kernel, class Viscosity, class Diffusion>
class FluidForces final : public ForceModel<Dim> {
 public:
  FluidForces(const SchemeOptions<Dim>& o, Viscosity visc, Diffusion diff)
      : opt_(o), kernel_(o.h), visc_(visc), diff_(diff) {
    eos_.rho0 = o.rho0;
    eos_.c0 = o.c0;
    eos_.gamma = o.gamma;
    eta2_ = 0.01 * o.h * o.h;
    w_dp_ = kernel_.W(o.dp);
    viscous_dt_limit_ = Viscosity::dt_limit(o);
  }

  const char* description() const override { return Kernel::name; }
  KernelType kernel() const override { return Kernel::type; }
  ViscosityType viscosity() const override { return Viscosity::type; }
  Real viscous_dt_limit() const override { return viscous_dt_limit_; }

  using ForceModel<Dim>::compute;
  void compute(ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
               const SurfaceSamples<Dim>& samples, Derivatives<Dim>& out) override {
    const int n = static_cast<int>(ps.size());
    out.resize(n, opt_.xsph);
    prepare_pressures(ps, grid);
    // Pressure integration's surface pressures, from the pressures just set.
    extrapolate_to_surface_samples(ps, grid, kernel_, opt_.gravity, samples, out.surface_pressure);
    visc_.prepare(ps, grid, kernel_);
    const bool dbc = opt_.boundary == BoundaryType::Dbc;
    Real max_acc = 0.0, max_mu = 0.0;
    parallel_over(grid.sorted_order(), max_acc, max_mu, [&](int a, Real& macc, Real& mmu) {
      if (ps.kind[a] == ParticleKind::Fluid) {
        fluid_particle(ps, grid, a, out, macc, mmu);
      } else if (dbc || ps.kind[a] == ParticleKind::Body) {
        boundary_particle(ps, grid, a, out, dbc);
      }
    });
    out.max_acceleration = max_acc;
    out.max_mu = max_mu;
  }

 private:
  void prepare_pressures(ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid) {
    const int n = static_cast<int>(ps.size());
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
      if (ps.kind[i] == ParticleKind::Fluid) ps.pressure[i] = eos_.pressure(ps.density[i]);
    if (opt_.boundary == BoundaryType::Adami)
      AdamiBoundary{}.update(ps, grid, kernel_, eos_, opt_.gravity);
    else
      DynamicBoundary{}.update(ps, grid, kernel_, eos_, opt_.gravity);
    p_over_rho2_.resize(n);
    tensile_r_.assign(opt_.tensile_correction ? n : 0, 0.0);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
      const Real pr2 = ps.pressure[i] / (ps.density[i] * ps.density[i]);
      p_over_rho2_[i] = pr2;
      // Monaghan (2000) artificial pressure: R_a = eps |p_a| / rho_a^2 where p_a < 0.
      if (opt_.tensile_correction) tensile_r_[i] = pr2 < 0.0 ? -opt_.tensile_epsilon * pr2 : 0.0;
    }
  }

  // Acceleration of a due to b per unit mass of b (antisymmetric in a, b).
  // visc_scale multiplies the viscous terms (the boundary factor for a
  // fluid-solid pair, 1 otherwise).
  Vec<Dim> pair_acceleration(const PairGeometry<Dim>& g, int a, int b, Real rr,
                             Real visc_scale) const {
    Real pterm = p_over_rho2_[a] + p_over_rho2_[b];
    if (visc_scale != 0.0) pterm += visc_scale * visc_.pressure_like(g);
    if (opt_.tensile_correction) {
      const Real f = kernel_.W(rr) / w_dp_;
      const Real f2 = f * f;
      pterm += (tensile_r_[a] + tensile_r_[b]) * f2 * f2;
    }
    Vec<Dim> acc = (-pterm * g.F) * g.r;
    if (visc_scale == 1.0) {
      visc_.add_vector(g, a, b, acc);
    } else if (visc_scale != 0.0) {
      Vec<Dim> visc = Vec<Dim>::Zero();
      visc_.add_vector(g, a, b, visc);
      acc += visc_scale * visc;
    }
    return acc;
  }

  PairGeometry<Dim> geometry(const ParticleSet<Dim>& ps, int a, int b, const Vec<Dim>& r, Real r2,
                             Real F) const {
    PairGeometry<Dim> g;
    g.r = r;
    g.r2 = r2;
    g.F = F;
    g.v = ps.velocity[a] - ps.velocity[b];
    g.vr = g.v.dot(r);
    g.rho_a = ps.density[a];
    g.rho_b = ps.density[b];
    g.inv_r2_eta2 = 1.0 / (r2 + eta2_);
    return g;
  }

  void fluid_particle(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid, int a,
                      Derivatives<Dim>& out, Real& max_acc, Real& max_mu) const {
    Vec<Dim> acc = Vec<Dim>::Zero();
    Vec<Dim> xsph = Vec<Dim>::Zero();
    Real drho = 0.0, mu = 0.0;
    grid.for_each_neighbor(a, ps.position, [&](int b, const Vec<Dim>& r, Real r2) {
      const Real rr = std::sqrt(r2);
      const Real F = kernel_.grad_factor(rr);
      const PairGeometry<Dim> g = geometry(ps, a, b, r, r2, F);
      const Real mb = ps.mass[b];
      const bool solid = ps.kind[b] != ParticleKind::Fluid;
      acc += mb * pair_acceleration(g, a, b, rr, solid ? opt_.boundary_viscosity_factor : 1.0);
      drho += mb * g.vr * F;
      mu = std::max(mu, std::abs(g.vr) * g.inv_r2_eta2);
      if (ps.kind[b] == ParticleKind::Fluid) {
        drho += diff_.rate(g, mb, opt_.gravity);
        if (opt_.xsph) xsph -= (2.0 * mb / (g.rho_a + g.rho_b) * kernel_.W(rr)) * g.v;
      }
    });
    acc += opt_.gravity;
    out.acceleration[a] = acc;
    out.density_rate[a] = drho;
    if (opt_.xsph) out.xsph[a] = opt_.xsph_epsilon * xsph;
    max_acc = std::max(max_acc, acc.norm());
    max_mu = std::max(max_mu, opt_.h * mu);
  }

  void boundary_particle(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid, int a,
                         Derivatives<Dim>& out, bool dbc) const {
    const bool body = ps.kind[a] == ParticleKind::Body;
    Vec<Dim> force = Vec<Dim>::Zero();
    Real drho = 0.0;
    grid.for_each_neighbor(a, ps.position, [&](int b, const Vec<Dim>& r, Real r2) {
      if (ps.kind[b] != ParticleKind::Fluid) return;
      const Real rr = std::sqrt(r2);
      const Real F = kernel_.grad_factor(rr);
      const PairGeometry<Dim> g = geometry(ps, a, b, r, r2, F);
      const Real mb = ps.mass[b];
      if (dbc) drho += mb * g.vr * F;
      if (body) force += mb * pair_acceleration(g, a, b, rr, opt_.boundary_viscosity_factor);
    });
    out.density_rate[a] = drho;
    out.boundary_force[a] = ps.mass[a] * force;
  }

  SchemeOptions<Dim> opt_;
  Kernel kernel_;
  Viscosity visc_;
  Diffusion diff_;
  TaitEquationOfState eos_;
  Real eta2_ = 0.0, w_dp_ = 1.0, viscous_dt_limit_ = 0.0;
  std::vector<Real> p_over_rho2_, tensile_r_;
};

}  // namespace floatsph
