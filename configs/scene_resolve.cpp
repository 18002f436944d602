#include "configs/scene_resolve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "configs/shape_geometry.h"

namespace floatsph {

namespace {

Real fluid_top(const SceneConfig& scene) {
  Real top = -std::numeric_limits<Real>::infinity();
  for (const auto& block : scene.fluid.blocks) top = std::max(top, block.max.z());
  return top;
}

}  // namespace

int kernel_support_layers(const SchemeConfig& scheme) {
  return static_cast<int>(std::ceil(2 * scheme.h_over_dp - 1e-9));
}

Real largest_start_speed(const SceneConfig& scene) {
  Real speed = 0;
  for (const auto& block : scene.fluid.blocks) speed = std::max(speed, block.velocity.norm());
  for (const auto& body : scene.bodies) {
    if (body.motion == MotionKind::Fixed) continue;
    const Real reach = body_reach(body);
    Real v = body.velocity.norm() + body.angular_velocity.norm() * reach;
    const auto& p = body.prescribed;
    if (body.motion == MotionKind::Prescribed && p.type == PrescribedKind::Sinusoid) {
      v += 2 * std::numbers::pi_v<Real> / p.period * p.amplitude.norm();
    }
    if (body.motion == MotionKind::Prescribed && p.type == PrescribedKind::VelocityTable) {
      for (const auto& row : p.table)
        v = std::max(v, row.velocity.norm() + body.angular_velocity.norm() * reach);
    }
    if (body.motion == MotionKind::Free) {
      // A body above the water falls onto it.
      const Real drop = std::max<Real>(body.position.z() - fluid_top(scene), 0);
      v = std::max(v, std::sqrt(body.velocity.squaredNorm() + 2 * scene.gravity.norm() * drop));
    }
    speed = std::max(speed, v);
  }
  return speed;
}

Real derive_sound_speed(const SceneConfig& scene) {
  Real height = 0;
  for (const auto& block : scene.fluid.blocks) {
    height = std::max(height, block.max.z() - scene.domain.tank.min.z());
  }
  const Real fall_speed = std::sqrt(2 * scene.gravity.norm() * height);
  return 10 * std::max(fall_speed, largest_start_speed(scene));
}

void resolve_scene(SceneConfig& scene, const SourceMap& source) {
  if (scene.fluid.sound_speed_auto) {
    scene.fluid.sound_speed = derive_sound_speed(scene);
    if (!(scene.fluid.sound_speed > 0)) {
      source.fail("fluid.sound_speed",
                  "auto cannot derive a sound speed: there is no gravity, no moving body and no "
                  "initial fluid velocity; give a number in m/s");
    }
  }
  const int layers = kernel_support_layers(scene.scheme);
  if (scene.domain.tank.layers == 0) scene.domain.tank.layers = layers;
  for (auto& wall : scene.domain.walls) {
    if (wall.layers == 0) wall.layers = layers;
  }
  for (auto& body : scene.bodies) {
    if (body.shell.layers == 0) body.shell.layers = layers;
  }
  if (scene.domain.bounds_margin == 0) {
    const Vec3 extent = scene.domain.tank.max - scene.domain.tank.min;
    scene.domain.bounds_margin = 0.5 * extent.maxCoeff();
  }
}

}  // namespace floatsph
