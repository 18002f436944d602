// Turns a SceneConfig into the fluid side of a run: scheme options, the
// particles of fluid blocks, tank and walls, the probes and escape bounds.
#pragma once

#include <memory>
#include <vector>

#include "configs/scene_config.h"
#include "sph/particle_set.h"
#include "sph/probes.h"
#include "sph/scheme_options.h"

namespace floatsph {

template <int Dim>
struct FluidSetup {
  SchemeOptions<Dim> scheme;
  ParticleSet<Dim> particles;
  std::vector<std::unique_ptr<Probe<Dim>>> probes;
  Vec<Dim> bounds_lo, bounds_hi;  // a fluid particle outside has escaped
  Real fluid_height = 0.0;        // largest still-water depth, for c0
};

// Scheme options only (h, c0 and every term), from the scene.
template <int Dim>
SchemeOptions<Dim> scheme_options_from(const SceneConfig& scene);

// Speed of sound c0 of the scene (already resolved from `auto` by the loader).
Real resolve_sound_speed(const SceneConfig& scene);

// Builds fluid and wall particles with hydrostatic densities, and probes.
// Bodies are added by the body coupling afterwards.
template <int Dim>
FluidSetup<Dim> build_fluid(const SceneConfig& scene);

template <int Dim>
Vec<Dim> to_dim(const Vec3& v) {
  return from_world3<Dim>(v);
}

}  // namespace floatsph
