// `floatsph benchmark`: the 2D dam break laid out as Koshizuka & Oka (1996)
// (column 1 m wide and 2 m high in a tank 4 m long) at several particle
// counts and thread counts, modern preset, printing particles, steps, wall
// seconds, particle-steps per second and where the time goes.
#pragma once

#include "configs/scene_config.h"

namespace floatsph {

// The benchmark scene with about `fluid_particles` fluid particles.
SceneConfig dam_break_benchmark_scene(long fluid_particles);

int run_benchmark_cli(int argc, char** argv);

}  // namespace floatsph
