// Particle placement on a lattice of spacing dp: fluid boxes and polygons,
// box tanks and polyline walls, and the hydrostatic initial density.
#pragma once

#include <cmath>
#include <vector>

#include "sph/equation_of_state.h"
#include "sph/particle_set.h"

namespace floatsph {

// All fluid blocks share one lattice: nodes at origin + (i + 1/2) dp.
template <int Dim>
struct Lattice {
  Vec<Dim> origin = Vec<Dim>::Zero();
  Real dp = 0.01;
};

// Lattice index range [first, last] of the nodes origin + (i + 1/2) dp
// within [lo, hi] along one axis (within a round-off of 1e-9 dp).
inline void lattice_node_range(Real origin, Real dp, Real lo, Real hi, long& first, long& last) {
  constexpr Real kTol = 1e-9;
  first = static_cast<long>(std::ceil((lo - origin) / dp - 0.5 - kTol));
  last = static_cast<long>(std::floor((hi - origin) / dp - 0.5 + kTol));
}

// Where a block filled from `origin` up to `hi` ends along that axis: the
// last node's cell face, origin + (last + 1) dp (0.25 m at dp 0.02 fills 13
// layers, to 0.26 m).
inline Real lattice_filled_top(Real origin, Real dp, Real hi) {
  long first = 0, last = 0;
  lattice_node_range(origin, dp, origin, hi, first, last);
  return origin + static_cast<Real>(last + 1) * dp;
}

// Fills the lattice nodes inside [lo, hi]; returns how many were added.
template <int Dim>
std::size_t add_fluid_box(ParticleSet<Dim>& ps, const Lattice<Dim>& lat, const Vec<Dim>& lo,
                          const Vec<Dim>& hi, Real rho0, const Vec<Dim>& velocity);

// 2D: fills the lattice nodes inside a simple polygon (x-z points).
std::size_t add_fluid_polygon(ParticleSet<2>& ps, const Lattice<2>& lat,
                              const std::vector<Vec<2>>& polygon, Real rho0,
                              const Vec<2>& velocity);

// Box tank whose interior is [lo, hi]: `layers` layers of wall particles
// outside it, at (k + 1/2) dp from the interior faces. With an open top the
// side walls stop at hi's vertical coordinate and there is no lid.
template <int Dim>
std::size_t add_tank_walls(ParticleSet<Dim>& ps, const Lattice<Dim>& lat, const Vec<Dim>& lo,
                           const Vec<Dim>& hi, int layers, bool open_top, Real rho0);

// 2D: a wall along a polyline, particles every ~dp along it and `layers`
// layers offset by dp to the right of the direction of travel (a floor
// drawn from left to right has its layers below it).
std::size_t add_polyline_wall(ParticleSet<2>& ps, const std::vector<Vec<2>>& points, Real dp,
                              int layers, Real rho0);

// Removes fluid particles closer than `clearance` to any boundary particle.
template <int Dim>
std::size_t remove_fluid_near_boundary(ParticleSet<Dim>& ps, Real clearance);

// Sets the density of fluid (and boundary) particles to the hydrostatic
// value of their depth below the free surface of their column, so that
// still water starts at rest. Columns are lattice columns along gravity.
template <int Dim>
void set_hydrostatic_density(ParticleSet<Dim>& ps, const TaitEquationOfState& eos,
                             const Vec<Dim>& gravity, Real dp);

// Number of boundary layers that covers the kernel support 2h.
inline int layers_for_support(Real h, Real dp) {
  return static_cast<int>(std::ceil(2.0 * h / dp - 1e-9));
}

}  // namespace floatsph
