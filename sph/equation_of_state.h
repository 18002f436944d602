// Tait equation of state, p = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma
// (Monaghan 1994; Batchelor 1967).
#pragma once

#include <cmath>

#include "sph/real.h"

namespace floatsph {

struct TaitEquationOfState {
  Real rho0 = 1000.0;
  Real c0 = 10.0;
  Real gamma = 7.0;

  Real B() const { return c0 * c0 * rho0 / gamma; }

  Real pressure(Real rho) const {
    const Real x = rho / rho0;
    // gamma = 7 in practice: x^7 by multiplication is exact and far cheaper than pow.
    if (gamma == 7.0) {
      const Real x2 = x * x;
      const Real x3 = x2 * x;
      return B() * (x3 * x3 * x - 1.0);
    }
    return B() * (std::pow(x, gamma) - 1.0);
  }

  Real density(Real p) const { return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma); }

  // Speed of sound at density rho: c^2 = dp/drho.
  Real sound_speed(Real rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
};

}  // namespace floatsph
