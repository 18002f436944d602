// Viscosity policies for the momentum equation. Each adds its share of the
// acceleration of particle a due to neighbour b, per unit mass of b, so that
// the pair term is antisymmetric in (a, b) and momentum is conserved.
//
// A policy P<Dim> has: `type` (its ViscosityType) and `name` (its YAML name);
// `from_options(o)`, the policy for a run's options; `dt_limit(o)`, the
// largest stable step it allows (+infinity for none); `prepare(ps, grid,
// kernel)`, a pass before the pair loop of each force evaluation; and the
// pair terms `pressure_like(g)` (added to p_a/rho_a^2 + p_b/rho_b^2) and
// `add_vector(g, a, b, acc)`. A new model: its policy here, one line in
// sph/viscosity_list.def, and its tests.
#pragma once

#include <limits>
#include <vector>

#include "sph/neighbor_grid.h"
#include "sph/particle_set.h"
#include "sph/real.h"
#include "sph/scheme_options.h"
#include "sph/sps_stress.h"

namespace floatsph {

// Quantities of one pair a-b shared by every term.
template <int Dim>
struct PairGeometry {
  Vec<Dim> r;  // r_ab = r_a - r_b
  Real r2;     // |r_ab|^2
  Real F;      // grad_a W_ab = r_ab * F
  Vec<Dim> v;  // v_ab = v_a - v_b
  Real vr;     // v_ab . r_ab
  Real rho_a, rho_b;
  Real inv_r2_eta2;  // 1 / (r^2 + eta^2), shared by several terms
};

// What a policy without a time-step limit or a pre-pass inherits.
struct ViscosityDefaults {
  template <int Dim>
  static Real dt_limit(const SchemeOptions<Dim>&) {
    return std::numeric_limits<Real>::infinity();
  }
  template <int Dim, class Kernel>
  void prepare(const ParticleSet<Dim>&, const NeighborGrid<Dim>&, const Kernel&) {}
};

template <int Dim>
struct NoViscosity : ViscosityDefaults {
  static constexpr ViscosityType type = ViscosityType::None;
  static constexpr const char* name = "none";
  static NoViscosity from_options(const SchemeOptions<Dim>&) { return {}; }
  Real pressure_like(const PairGeometry<Dim>&) const { return 0.0; }
  void add_vector(const PairGeometry<Dim>&, int, int, Vec<Dim>&) const {}
};

// Monaghan (1992) artificial viscosity, Pi_ab = -alpha c mu_ab / rho_bar.
template <int Dim>
struct ArtificialViscosity : ViscosityDefaults {
  static constexpr ViscosityType type = ViscosityType::Artificial;
  static constexpr const char* name = "artificial";
  Real alpha_c_h = 0.0;  // alpha * c0 * h
  static ArtificialViscosity from_options(const SchemeOptions<Dim>& o) {
    ArtificialViscosity v;
    v.alpha_c_h = o.alpha * o.c0 * o.h;
    return v;
  }
  Real pressure_like(const PairGeometry<Dim>& g) const {
    if (g.vr >= 0.0) return 0.0;
    const Real mu_over_h = g.vr * g.inv_r2_eta2;
    return -alpha_c_h * mu_over_h * 2.0 / (g.rho_a + g.rho_b);
  }
  void add_vector(const PairGeometry<Dim>&, int, int, Vec<Dim>&) const {}
};

// Lo & Shao (2002) laminar viscosity, 4 nu r.gradW / ((rho_a+rho_b)(r^2+eta^2)) v_ab.
template <int Dim>
struct LaminarViscosity : ViscosityDefaults {
  static constexpr ViscosityType type = ViscosityType::Laminar;
  static constexpr const char* name = "laminar";
  Real four_nu = 0.0;
  static LaminarViscosity from_options(const SchemeOptions<Dim>& o) {
    LaminarViscosity v;
    v.four_nu = 4.0 * o.nu;
    return v;
  }
  // Viscous diffusion limit dt <= 0.125 h^2 / nu (Morris et al. 1997).
  static Real dt_limit(const SchemeOptions<Dim>& o) { return 0.125 * o.h * o.h / o.nu; }
  Real pressure_like(const PairGeometry<Dim>&) const { return 0.0; }
  void add_vector(const PairGeometry<Dim>& g, int, int, Vec<Dim>& acc) const {
    acc += (four_nu * g.r2 * g.F * g.inv_r2_eta2 / (g.rho_a + g.rho_b)) * g.v;
  }
};

// Laminar viscosity plus the SPS turbulence closure of Dalrymple & Rogers (2006):
// sum_b m_b (tau_a/rho_a^2 + tau_b/rho_b^2) . grad_a W_ab, tau from a
// Smagorinsky eddy viscosity computed before the pair loop (see sps_stress.h).
template <int Dim>
struct LaminarSpsViscosity : ViscosityDefaults {
  static constexpr ViscosityType type = ViscosityType::LaminarSps;
  static constexpr const char* name = "laminar_sps";
  LaminarViscosity<Dim> laminar;
  Real dp = 0.0, cs = 0.0, ci = 0.0;    // particle spacing, Smagorinsky and Yoshizawa constants
  std::vector<Mat<Dim>> tau_over_rho2;  // tau_a / rho_a^2 per particle
  static LaminarSpsViscosity from_options(const SchemeOptions<Dim>& o) {
    LaminarSpsViscosity v;
    v.laminar = LaminarViscosity<Dim>::from_options(o);
    v.dp = o.dp, v.cs = o.sps_cs, v.ci = o.sps_ci;
    return v;
  }
  static Real dt_limit(const SchemeOptions<Dim>& o) { return LaminarViscosity<Dim>::dt_limit(o); }
  template <class Kernel>
  void prepare(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid, const Kernel& kernel) {
    compute_sps_stress(ps, grid, kernel, dp, cs, ci, tau_over_rho2);
  }
  Real pressure_like(const PairGeometry<Dim>&) const { return 0.0; }
  void add_vector(const PairGeometry<Dim>& g, int a, int b, Vec<Dim>& acc) const {
    laminar.add_vector(g, a, b, acc);
    acc += (tau_over_rho2[a] + tau_over_rho2[b]) * (g.r * g.F);
  }
};

}  // namespace floatsph
