// Time derivatives produced by one force evaluation.
#pragma once

#include <vector>

#include "sph/real.h"

namespace floatsph {

template <int Dim>
struct Derivatives {
  std::vector<Vec<Dim>> acceleration;  // fluid: dv/dt including gravity
  std::vector<Real> density_rate;      // drho/dt (fluid; boundary with DBC)
  std::vector<Vec<Dim>> xsph;          // XSPH velocity correction (fluid), if enabled
  std::vector<Vec<Dim>> boundary_force;  // force on each body-shell particle from the fluid
  std::vector<Real> surface_pressure;    // fluid pressure at each SurfaceSamples point
  Real max_acceleration = 0.0;         // max |dv/dt| over fluid particles
  Real max_mu = 0.0;                   // max |h v.r/(r^2+eta^2)| over fluid pairs

  void resize(std::size_t n, bool with_xsph) {
    acceleration.assign(n, Vec<Dim>::Zero());
    density_rate.assign(n, 0.0);
    boundary_force.assign(n, Vec<Dim>::Zero());
    if (with_xsph)
      xsph.assign(n, Vec<Dim>::Zero());
    else
      xsph.clear();
  }
};

}  // namespace floatsph
