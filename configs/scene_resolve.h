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

// A body's speed times how much faster the flow it drives can be: for a
// wedge the spray root's (pi/2) cot(deadrise) (at least 1; deadrise taken
// as at least 5 degrees), 1 for other shapes.
Real driven_flow_factor(const BodyConfig& body);

// The fastest flow speed the scene starts with or soon drives: the largest
// start speed, and every body's start speed times its driven_flow_factor.
// sound_speed: auto is 10 times this (or 10 sqrt(2 g H) if larger).
Real largest_driven_flow_speed(const SceneConfig& scene);

// The wavemaker paddle's largest stroke |X| at the still-water line and its
// largest stroke rate: X1 + |X2| and omega (X1 + 2 |X2|) for a regular wave
// (waves/paddle_signal.h), the table's largest |x| and |dx/dt| between rows
// for a file; 0 without a `waves` section.
Real paddle_stroke_peak(const SceneConfig& scene);
Real paddle_speed_peak(const SceneConfig& scene);

// c0 = 10 max(sqrt(2 |g| H_max), largest_driven_flow_speed), H_max the highest
// fluid block top above the tank floor. 0 when nothing moves or falls.
Real derive_sound_speed(const SceneConfig& scene);

// Fills every auto value: sound speed (fails at fluid.sound_speed when it
// comes out 0), tank / wall / shell layers, bounds margin, the absorption
// probe's distance (waves.probe_distance 0: paddle_stroke_peak + 2 h + dp).
void resolve_scene(SceneConfig& scene, const SourceMap& source);

}  // namespace floatsph
