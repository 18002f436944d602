// Density diffusion policies for the continuity equation, applied to
// fluid-fluid pairs: delta h c0 sum_b psi_ab . grad_a W_ab V_b.
#pragma once

#include "sph/real.h"
#include "sph/viscosity.h"

namespace floatsph {

// rate(g, rho_ab, vol_b, g_dot_r, local_a, level_a): the pair's share of
// drho_a/dt, with rho_ab = rho_a - rho_b, vol_b = m_b / rho_b, g_dot_r =
// gravity . r_ab, and for Fourtakas' hydrostatic term about p_a, local_a =
// B / (B + p_a) and level_a = (1 + p_a/B)^(1/gamma) = rho_a / rho0 (Tait).
struct NoDiffusion {
  static constexpr const char* name = "none";
  static constexpr bool reads_pressure = false;  // takes no local_a, level_a
  template <class T>
  T rate(const PairScalars<T>&, T, T, T, T = T(1), T = T(1)) const {
    return T(0);
  }
};

// Molteni & Colagrossi (2009): psi_ab = 2 (rho_a - rho_b) r_ab / (r^2 + eta^2)... with the sign
// chosen so that a denser neighbour raises rho_a (r_ab . grad_a W_ab < 0).
struct MolteniDiffusion {
  static constexpr const char* name = "molteni";
  static constexpr bool reads_pressure = false;
  Real coeff = 0.0;  // 2 delta h c0
  template <class T>
  T rate(const PairScalars<T>& g, T rho_ab, T vol_b, T, T = T(1), T = T(1)) const {
    return T(coeff) * rho_ab * g.r2 * g.F * g.inv_r2_eta2 * vol_b;
  }
};

// Fourtakas et al. (2019), Comput. Fluids 190:346: diffuse only the dynamic
// density, rho minus its hydrostatic part. Published, rho^H_a - rho^H_b comes
// from the Tait law with p^H_a - p^H_b = rho0 g . r_ab, expanded about p = 0.
// Here it is the difference along the column the SPH momentum equation holds
// at rest, grad p = rho g with the particles' own density (a compressible
// column): c^2(rho) d rho / rho = g . dx gives, exactly,
//   (rho_b/rho0)^(gamma-1) = (rho_a/rho0)^(gamma-1) - (1 - 1/gamma) rho0 g.r_ab / B,
// expanded here to second order about particle a:
//   rho_a - rho_b = rho0 level_a (x'/gamma) (1 - (1/gamma - 1/2) x'),
//   x' = x local_a level_a, x = rho0 g.r_ab / B, local_a = B/(B + p_a),
//   level_a = rho_a/rho0.
// The published form leaves (1 + p/B)^(1 - 1/gamma) - 1 of the hydrostatic
// gradient (3 % at the bottom of water 0.2 m deep at c0 = 20 m/s), the form
// about p_a with rho0 g in place of rho_a g still p_a/(gamma B) (0.37 %), to
// be diffused as if it were dynamic: still water's pressure then creeps
// (docs/stability/FINDINGS.md).
struct FourtakasDiffusion {
  static constexpr const char* name = "fourtakas";
  static constexpr bool reads_pressure = true;  // local_a and level_a
  Real coeff = 0.0;                             // 2 delta h c0
  Real rho0 = 1000.0;
  Real rho0_over_B = 0.0;
  Real inv_gamma = 1.0 / 7.0;
  template <class T>
  T rate(const PairScalars<T>& g, T rho_ab, T vol_b, T g_dot_r, T local_a = T(1),
         T level_a = T(1)) const {
    const T x = T(rho0_over_B) * g_dot_r * local_a * level_a;
    const T hydro = T(rho0 * inv_gamma) * level_a * x * (T(1) - T(inv_gamma - 0.5) * x);
    return T(coeff) * (rho_ab - hydro) * g.r2 * g.F * g.inv_r2_eta2 * vol_b;
  }
};

}  // namespace floatsph
