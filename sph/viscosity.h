// Viscosity policies for the momentum equation. Each adds its share of the
// acceleration of particle a due to neighbour b, per unit mass of b, so that
// the pair term is antisymmetric in (a, b) and momentum is conserved.
//
// A policy P<Dim> has: `type` (its ViscosityType) and `name` (its YAML name);
// `from_options(o)`, the policy for a run's options; `dt_limit(o)`, the
// largest stable step it allows (+infinity for none); `prepare(ps, grid,
// kernel)`, a pass before the pair loop of each force evaluation; and the
// branch-free pair terms `pressure_like(g)` (added to p_a/rho_a^2 +
// p_b/rho_b^2) and `velocity_coeff(g)` (times v_ab), templated on the
// arithmetic type; `has_stress` and `stress(a, b, grad W)` for a tensor term. A new model: its
// policy here, one line in sph/viscosity_list.def, and its tests.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "sph/neighbor_grid.h"
#include "sph/particle_set.h"
#include "sph/real.h"
#include "sph/scheme_options.h"
#include "sph/sps_stress.h"

namespace floatsph {

// Scalars of one pair a-b shared by every term, in the pair loop's
// arithmetic type T (float or double: scheme.precision).
template <class T>
struct PairScalars {
  T r2;           // |r_ab|^2
  T F;            // grad_a W_ab = r_ab * F
  T vr;           // v_ab . r_ab
  T inv_rho_sum;  // 1 / (rho_a + rho_b)
  T inv_r2_eta2;  // 1 / (r^2 + eta^2), shared by several terms
};

// What a policy without a time-step limit, a pre-pass, a velocity term or a
// stress term inherits.
struct ViscosityDefaults {
  template <int Dim>
  static Real dt_limit(const SchemeOptions<Dim>&) {
    return std::numeric_limits<Real>::infinity();
  }
  template <int Dim, class Kernel>
  void prepare(const ParticleSet<Dim>&, const NeighborGrid<Dim>&, const Kernel&) {}
  // The pair terms (branch-free, for the vectorised loop): pressure_like(g)
  // is added to p_a/rho_a^2 + p_b/rho_b^2, velocity_coeff(g) multiplies v_ab.
  template <class T>
  T pressure_like(const PairScalars<T>&) const {
    return T(0);
  }
  template <class T>
  T velocity_coeff(const PairScalars<T>&) const {
    return T(0);
  }
  // A per-particle stress tensor term (tau_a/rho_a^2 + tau_b/rho_b^2) . grad W
  // (only LaminarSps; the pair loop then runs it in double, unvectorised).
  static constexpr bool has_stress = false;
};

template <int Dim>
struct NoViscosity : ViscosityDefaults {
  static constexpr ViscosityType type = ViscosityType::None;
  static constexpr const char* name = "none";
  static NoViscosity from_options(const SchemeOptions<Dim>&) { return {}; }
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
  // Only approaching pairs (v.r < 0); mu_ab / h = v.r / (r^2 + eta^2). The
  // min, not a select: a branch on the sign of v.r mispredicts half the time.
  template <class T>
  T pressure_like(const PairScalars<T>& g) const {
    // A min of values, not std::min's reference (which the vectoriser
    // reads as a gather from the pair's scalars).
    const T vr = g.vr;
    const T approaching = vr < T(0) ? vr : T(0);
    return T(-2 * alpha_c_h) * approaching * g.inv_r2_eta2 * g.inv_rho_sum;
  }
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
  template <class T>
  T velocity_coeff(const PairScalars<T>& g) const {
    return T(four_nu) * g.r2 * g.F * g.inv_r2_eta2 * g.inv_rho_sum;
  }
};

// Laminar viscosity plus the SPS turbulence closure of Dalrymple & Rogers (2006):
// sum_b m_b (tau_a/rho_a^2 + tau_b/rho_b^2) . grad_a W_ab, tau from a
// Smagorinsky eddy viscosity computed before the pair loop (see sps_stress.h).
template <int Dim>
struct LaminarSpsViscosity : ViscosityDefaults {
  static constexpr ViscosityType type = ViscosityType::LaminarSps;
  static constexpr const char* name = "laminar_sps";
  static constexpr bool has_stress = true;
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
  template <class T>
  T velocity_coeff(const PairScalars<T>& g) const {
    return laminar.velocity_coeff(g);
  }
  Vec<Dim> stress(int a, int b, const Vec<Dim>& grad_w) const {
    return (tau_over_rho2[a] + tau_over_rho2[b]) * grad_w;
  }
};

}  // namespace floatsph
