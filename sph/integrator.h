// Time integrators. Each takes two force evaluations per step; `evaluate(t)`
// places moving boundaries at time t, rebuilds the neighbour grid and
// computes the derivatives of the current state.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "sph/derivatives.h"
#include "sph/particle_set.h"
#include "sph/scheme_options.h"

namespace floatsph {

template <int Dim>
class Integrator {
 public:
  using Evaluate = std::function<void(Real t)>;
  using ChooseDt = std::function<Real()>;
  virtual ~Integrator() = default;
  // Advances ps from t by one step; returns the dt taken. `choose_dt` is
  // called after the first evaluation (derivatives at time t are known).
  virtual Real step(ParticleSet<Dim>& ps, Derivatives<Dim>& d, Real t, const Evaluate& evaluate,
                    const ChooseDt& choose_dt) = 0;
};

// Options shared by the integrators.
struct IntegratorSettings {
  bool boundary_density = true;  // DBC: boundary densities follow the continuity equation
  Real rho0 = 1000.0;            // floor for boundary densities
};

template <int Dim>
std::unique_ptr<Integrator<Dim>> make_integrator(IntegratorType type, IntegratorSettings s);

}  // namespace floatsph
