#include "configs/scene_resolve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "configs/shape_geometry.h"
#include "waves/linear_wave.h"
#include "waves/wavemaker_theory.h"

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

namespace {

// X1 and |X2| of a regular wave's paddle motion.
std::pair<Real, Real> regular_strokes(const SceneConfig& s) {
  const WavesConfig& w = s.waves;
  const RegularWave wave = regular_wave(w.height, w.period, w.depth, s.gravity.norm());
  const Real x1 = 0.5 * w.height / height_to_stroke({w.type, w.hinge}, wave.kh, w.depth);
  const Real x2 =
      w.second_order ? std::abs(madsen_second_order_stroke(w.height, wave.kh, w.depth)) : 0.0;
  return {x1, x2};
}

}  // namespace

Real paddle_stroke_peak(const SceneConfig& s) {
  const WavesConfig& w = s.waves;
  if (!w.enabled) return 0;
  if (w.file.empty()) {
    const auto [x1, x2] = regular_strokes(s);
    return x1 + x2;
  }
  Real peak = 0;
  for (const auto& row : w.table) peak = std::max(peak, std::abs(row.x));
  return peak;
}

Real paddle_speed_peak(const SceneConfig& s) {
  const WavesConfig& w = s.waves;
  if (!w.enabled) return 0;
  if (w.file.empty()) {
    const auto [x1, x2] = regular_strokes(s);
    return 2 * std::numbers::pi_v<Real> / w.period * (x1 + 2 * x2);
  }
  Real peak = 0;
  for (std::size_t i = 1; i < w.table.size(); ++i)
    peak = std::max(peak,
                    std::abs(w.table[i].x - w.table[i - 1].x) / (w.table[i].t - w.table[i - 1].t));
  return peak;
}

Real driven_flow_factor(const BodyConfig& body) {
  if (body.shape.type != ShapeType::Wedge) return 1;
  // Wagner (1932): the spray root of a wedge entering at V runs along the
  // water at dc/dt = (pi/2) V cot(beta), and the peak pressure is about
  // rho (dc/dt)^2 / 2 there. Deadrise below 5 degrees is a flat impact,
  // whose pressure is acoustic whatever c0 is: the factor stops there.
  const Real beta = std::max<Real>(body.shape.deadrise_deg, 5) * std::numbers::pi_v<Real> / 180;
  return std::max<Real>(1, 0.5 * std::numbers::pi_v<Real> / std::tan(beta));
}

namespace {

// How fast body moves when it starts or soon after (largest_start_speed).
Real body_start_speed(const SceneConfig& scene, const BodyConfig& body) {
  if (body.motion == MotionKind::Fixed) return 0;
  const Real reach = body_reach(body);
  Real v = body.velocity.norm() + body.angular_velocity.norm() * reach;
  const auto& p = body.prescribed;
  if (body.motion == MotionKind::Prescribed && p.type == PrescribedKind::Sinusoid) {
    // The ramp adds at most A r' <= A pi / (2 ramp) to A omega.
    const Real w = 2 * std::numbers::pi_v<Real> / p.period;
    v += (w + (p.ramp > 0 ? std::numbers::pi_v<Real> / (2 * p.ramp) : 0)) * p.amplitude.norm();
  }
  if (body.motion == MotionKind::Prescribed && p.type == PrescribedKind::VelocityTable) {
    for (const auto& row : p.table)
      v = std::max(v, row.velocity.norm() + body.angular_velocity.norm() * reach);
  }
  if (scene.waves.enabled && body.name == scene.waves.paddle) {
    // A flap's top moves faster than its still-water line.
    Vec3 lo, hi;
    body_world_bounds(body, scene.dimension, lo, hi);
    const Real arm = scene.waves.depth - scene.waves.hinge;
    const Real top = hi.z() - scene.domain.tank.min.z() - scene.waves.hinge;
    const Real lever = scene.waves.type == PaddleKind::Flap ? std::max<Real>(1, top / arm) : 1;
    v = std::max(v, paddle_speed_peak(scene) * lever);
  }
  if (body.motion == MotionKind::Free) {
    // A body above the water falls onto it.
    const Real drop = std::max<Real>(body.position.z() - fluid_top(scene), 0);
    v = std::max(v, std::sqrt(body.velocity.squaredNorm() + 2 * scene.gravity.norm() * drop));
  }
  return v;
}

}  // namespace

Real largest_start_speed(const SceneConfig& scene) {
  Real speed = 0;
  for (const auto& block : scene.fluid.blocks) speed = std::max(speed, block.velocity.norm());
  for (const auto& body : scene.bodies) speed = std::max(speed, body_start_speed(scene, body));
  return speed;
}

Real largest_driven_flow_speed(const SceneConfig& scene) {
  Real speed = largest_start_speed(scene);
  for (const auto& body : scene.bodies)
    speed = std::max(speed, body_start_speed(scene, body) * driven_flow_factor(body));
  return speed;
}

Real derive_sound_speed(const SceneConfig& scene) {
  Real height = 0;
  for (const auto& block : scene.fluid.blocks) {
    height = std::max(height, block.max.z() - scene.domain.tank.min.z());
  }
  const Real fall_speed = std::sqrt(2 * scene.gravity.norm() * height);
  return 10 * std::max(fall_speed, largest_driven_flow_speed(scene));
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
  if (scene.waves.enabled && scene.waves.probe_distance == 0) {
    scene.waves.probe_distance =
        paddle_stroke_peak(scene) + 2 * smoothing_length(scene) + scene.fluid.dp;
    // A period or height far outside any flume (found by tools/fuzz.py:
    // period 1e20 s) gives no finite stroke; said here, where the line is known.
    if (!std::isfinite(scene.waves.probe_distance))
      source.fail("waves.period",
                  "the wave of this period, waves.height and waves.depth needs a paddle stroke "
                  "that is not finite");
  }
  if (scene.domain.bounds_margin == 0) {
    const Vec3 extent = scene.domain.tank.max - scene.domain.tank.min;
    scene.domain.bounds_margin = 0.5 * extent.maxCoeff();
  }
}

}  // namespace floatsph
