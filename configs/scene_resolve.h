// Values a scene leaves on "auto", derived from the rest of the scene.
#pragma once

#include "configs/scene_config.h"
#include "configs/source_map.h"

namespace floatsph {

// Particle layers that cover the kernel support 2h (both kernels reach q = 2):
// ceil(2 h_over_dp).
int kernel_support_layers(const SchemeConfig& scheme);

// The fastest speed the scene starts with or soon reaches: fluid blocks'
// initial velocities; moving bodies' velocity plus |omega| times their reach,
// sinusoid and table peaks; free bodies falling from their centre of mass
// onto the highest fluid block top.
Real largest_start_speed(const SceneConfig& scene);

// c0 = 10 max(sqrt(2 |g| H_max), largest_start_speed), H_max the highest
// fluid block top above the tank floor. 0 when nothing moves or falls.
Real derive_sound_speed(const SceneConfig& scene);

// Fills every auto value: sound speed (fails at fluid.sound_speed when it
// comes out 0), tank / wall / shell layers, bounds margin.
void resolve_scene(SceneConfig& scene, const SourceMap& source);

}  // namespace floatsph
