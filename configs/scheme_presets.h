// The two presets of shared/design/SCHEME.md: the defaults a scene starts
// from before its explicit scheme and coupling keys override them.
#pragma once

#include "configs/scene_config.h"

namespace floatsph {

// modern: Wendland C2, h = 1.5 dp, artificial viscosity 0.01, Fourtakas
// diffusion 0.1, DBC, symplectic, CFL 0.2, no XSPH / Shepard / tensile
// correction.
// paper (SPHysics v1, Vandamme et al.): cubic spline, coefh 0.92
// (h = 0.92 sqrt(dimension) dp), artificial viscosity 0.1, no density
// diffusion, DBC, predictor-corrector, CFL 0.2, XSPH 0.5, Shepard every 30
// steps, tensile correction 0.2.
SchemeConfig scheme_preset(Preset preset, int dimension);

// modern: every step, pairwise forces. paper: every 10 steps, pressure
// integration. Both: one body sub-step, Bullet.
CouplingConfig coupling_preset(Preset preset);

// modern: surface; paper: lattice (the study's choice).
ShellLayout shell_placement_preset(Preset preset);

}  // namespace floatsph
