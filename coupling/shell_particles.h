// The bodies' shell particles added to the particle set, after all fluid
// and walls (their ids are stable), with the hydrostatic density of the
// still water around them.
#pragma once

#include <vector>

#include "bodies/body_description.h"
#include "coupling/body_shell.h"
#include "coupling/still_water_levels.h"
#include "sph/particle_set.h"
#include "sph/scheme_options.h"

namespace floatsph {

// Adds the particles of shells[b] (body descs[b], placed as it starts) to
// ps and records their ids in the shell; gravity_down = -g_z. Shell
// particles take the fluid's particle mass rho0 dp^Dim.
template <int Dim>
void add_shell_particles(ParticleSet<Dim>& ps, std::vector<BodyShell>& shells,
                         const std::vector<BodyDescription>& descs,
                         const StillWaterLevels<Dim>& levels, const SchemeOptions<Dim>& scheme,
                         Real gravity_down);

}  // namespace floatsph
