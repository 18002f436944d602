// Fluid kept out of the bodies: a rigid body's volume holds no fluid.
//
// A shell of boundary particles dp apart is a porous wall for a fluid
// particle driven by an impact or squeezed between a body and a wall: at
// high pressure one can pass between two shell particles (stress suite,
// docs/stability/FINDINGS.md). After each step, a fluid particle found
// deeper than `limit` inside a body's true outline is moved along the
// outline's normal back onto it, and its velocity relative to the body
// loses its inward normal part (an inelastic collision with the surface,
// the position projection of Mueller et al. 2007, J. Vis. Commun. Image
// Represent. 18:109). The momentum taken from the particle is handed to the
// body as an impulse, so fluid and body together keep their momentum.
#pragma once

#include <vector>

#include "coupling/body_outline.h"
#include "sph/particle_set.h"

namespace floatsph {

// One body as the exclusion sees it at the step's end.
struct ExcludingBody {
  BodyOutline outline;
  Vec3 velocity = Vec3::Zero();          // of the centre, m/s
  Vec3 angular_velocity = Vec3::Zero();  // rad/s
  Real limit = 0;                        // depth inside the outline that is tolerated, m
};

struct ExclusionResult {
  int moved = 0;      // fluid particles moved back onto an outline
  Real deepest = 0;   // the deepest of them before the move, m
  int particle = -1;  // its index (then)
  Vec3 where = Vec3::Zero();
  // Per body: the impulse the particles gave it (N s, N s/m in 2D), and
  // its moment about the body's centre.
  std::vector<Vec3> impulse, angular_impulse;
};

// The depth tolerated inside an outline: a quarter dp (fluid at rest
// against a shell sits about dp/2 outside), and in a body thinner than a
// dp a quarter of its inner depth, so a particle caught in a one-dp
// plate's single row of shell particles is moved out.
Real exclusion_limit(const BodyOutline& o, Real dp);

// Moves the fluid particles of ps that lie deeper than each body's limit
// back onto its outline (bodies in scene order; a particle inside two
// bodies is moved out of each in turn).
template <int Dim>
ExclusionResult exclude_fluid(ParticleSet<Dim>& ps, const std::vector<ExcludingBody>& bodies);

}  // namespace floatsph
