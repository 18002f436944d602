// Viscosity policies for the momentum equation. Each adds its share of the
// acceleration of particle a due to neighbour b, per unit mass of b, so that
// the pair term is antisymmetric in (a, b) and momentum is conserved.
#pragma once

#include <vector>

#include "sph/real.h"

namespace floatsph {

// Quantities of one pair a-b shared by every term.
template <int Dim>
struct PairGeometry {
  Vec<Dim> r;      // r_ab = r_a - r_b
  Real r2;         // |r_ab|^2
  Real F;          // grad_a W_ab = r_ab * F
  Vec<Dim> v;      // v_ab = v_a - v_b
  Real vr;         // v_ab . r_ab
  Real rho_a, rho_b;
  Real inv_r2_eta2;  // 1 / (r^2 + eta^2), shared by several terms
};

struct NoViscosity {
  static constexpr bool needs_stress = false;
  static constexpr const char* name = "none";
  template <int Dim>
  Real pressure_like(const PairGeometry<Dim>&) const { return 0.0; }
  template <int Dim>
  void add_vector(const PairGeometry<Dim>&, int, int, Vec<Dim>&) const {}
};

// Monaghan (1992) artificial viscosity, Pi_ab = -alpha c mu_ab / rho_bar.
struct ArtificialViscosity {
  static constexpr bool needs_stress = false;
  static constexpr const char* name = "artificial";
  Real alpha_c_h = 0.0;  // alpha * c0 * h
  template <int Dim>
  Real pressure_like(const PairGeometry<Dim>& g) const {
    if (g.vr >= 0.0) return 0.0;
    const Real mu_over_h = g.vr * g.inv_r2_eta2;
    return -alpha_c_h * mu_over_h * 2.0 / (g.rho_a + g.rho_b);
  }
  template <int Dim>
  void add_vector(const PairGeometry<Dim>&, int, int, Vec<Dim>&) const {}
};

// Lo & Shao (2002) laminar viscosity, 4 nu r.gradW / ((rho_a+rho_b)(r^2+eta^2)) v_ab.
struct LaminarViscosity {
  static constexpr bool needs_stress = false;
  static constexpr const char* name = "laminar";
  Real four_nu = 0.0;
  template <int Dim>
  Real pressure_like(const PairGeometry<Dim>&) const { return 0.0; }
  template <int Dim>
  void add_vector(const PairGeometry<Dim>& g, int, int, Vec<Dim>& acc) const {
    acc += (four_nu * g.r2 * g.F * g.inv_r2_eta2 / (g.rho_a + g.rho_b)) * g.v;
  }
};

// Laminar viscosity plus the SPS turbulence closure of Dalrymple & Rogers (2006):
// sum_b m_b (tau_a/rho_a^2 + tau_b/rho_b^2) . grad_a W_ab, tau from a
// Smagorinsky eddy viscosity computed in a pre-pass (see sps_stress.h).
template <int Dim>
struct LaminarSpsViscosityT {
  static constexpr bool needs_stress = true;
  static constexpr const char* name = "laminar_sps";
  LaminarViscosity laminar;
  const std::vector<Mat<Dim>>* tau_over_rho2 = nullptr;  // tau_a / rho_a^2 per particle
  Real pressure_like(const PairGeometry<Dim>&) const { return 0.0; }
  void add_vector(const PairGeometry<Dim>& g, int a, int b, Vec<Dim>& acc) const {
    laminar.add_vector(g, a, b, acc);
    acc += ((*tau_over_rho2)[a] + (*tau_over_rho2)[b]) * (g.r * g.F);
  }
};

}  // namespace floatsph
