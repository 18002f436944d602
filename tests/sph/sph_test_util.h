// Small helpers shared by the sph/ unit tests.
#pragma once

#include <cmath>
#include <memory>
#include <random>

#include "sph/derivatives.h"
#include "sph/equation_of_state.h"
#include "sph/force_model.h"
#include "sph/lattice.h"
#include "sph/neighbor_grid.h"
#include "sph/particle_set.h"
#include "sph/scheme_options.h"

namespace floatsph::test {

// One force evaluation of the given scheme on ps (grid radius 2h).
template <int Dim>
Derivatives<Dim> evaluate(const SchemeOptions<Dim>& opt, ParticleSet<Dim>& ps) {
  auto model = make_force_model(opt);
  NeighborGrid<Dim> grid(2.0 * opt.h);
  grid.build(ps.position);
  Derivatives<Dim> d;
  model->compute(ps, grid, d);
  return d;
}

// A block of fluid [lo, hi] on the lattice of spacing dp with origin 0.
template <int Dim>
ParticleSet<Dim> fluid_block(const Vec<Dim>& lo, const Vec<Dim>& hi, Real dp, Real rho0 = 1000.0) {
  ParticleSet<Dim> ps;
  Lattice<Dim> lat;
  lat.dp = dp;
  add_fluid_box<Dim>(ps, lat, lo, hi, rho0, Vec<Dim>::Zero());
  return ps;
}

// Random velocities of magnitude up to vmax and densities rho0 (1 +- drel).
template <int Dim>
void perturb(ParticleSet<Dim>& ps, Real vmax, Real drel, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = u(rng);
    ps.velocity[i] = vmax / std::sqrt(static_cast<Real>(Dim)) * v;
    ps.density[i] *= 1.0 + drel * u(rng);
  }
}

// Still water [0, W] x [0, H] on the lattice of spacing o.dp in a tank of
// walls as deep as the kernel reaches (top open, H + 0.1 high), with
// hydrostatic densities for o's sound speed and gravity.
inline ParticleSet<2> still_water_tank(const SchemeOptions<2>& o, Real W, Real H) {
  ParticleSet<2> ps;
  Lattice<2> lat;
  lat.dp = o.dp;
  add_fluid_box<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(W, H), o.rho0, Vec<2>::Zero());
  add_tank_walls<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(W, H + 0.1), layers_for_support(o.h, o.dp),
                    true, o.rho0);
  TaitEquationOfState eos;
  eos.rho0 = o.rho0;
  eos.c0 = o.c0;
  set_hydrostatic_density(ps, eos, o.gravity, o.dp);
  return ps;
}

template <int Dim>
Vec<Dim> total_momentum(const ParticleSet<Dim>& ps, ParticleKind only = ParticleKind::Fluid) {
  Vec<Dim> p = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == only) p += ps.mass[i] * ps.velocity[i];
  return p;
}

}  // namespace floatsph::test
