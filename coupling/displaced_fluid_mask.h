// The fluid particles a body displaces, and their removal.
#pragma once

#include <vector>

#include "bodies/body_description.h"
#include "coupling/body_shell.h"
#include "sph/particle_set.h"

namespace floatsph {

// Marks (displaced[i] = 1) the fluid particles that the body d, placed as
// it starts, displaces (body_shell.h: displaced_fluid); particles already
// marked by an earlier body are left out. Only the particles in the body's
// world bounding box grown by dp can be.
template <int Dim>
void mark_displaced_fluid(const ParticleSet<Dim>& ps, const BodyDescription& d,
                          const ShellPlacement& placement, std::vector<char>& displaced);

// Removes the marked particles, keeping the others in their order.
template <int Dim>
void remove_marked_particles(ParticleSet<Dim>& ps, const std::vector<char>& marked);

}  // namespace floatsph
