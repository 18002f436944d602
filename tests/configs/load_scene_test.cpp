// Loading valid scenes: the issue's example, defaults, 3D, files.
#include <cmath>
#include <numbers>

#include "configs/scene_loader.h"
#include "scene_test_support.h"

namespace floatsph::test {
namespace {

TEST(LoadScene, DamBreakExampleFromString) {
  const SceneConfig s = load_scene_from_string(kDamBreak2d);
  EXPECT_EQ(s.name, "dam_break_2d");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(s.time.end, 1.5);
  EXPECT_DOUBLE_EQ(s.time.output_interval, 0.02);
  EXPECT_DOUBLE_EQ(s.time.probe_interval, 0.001);
  EXPECT_DOUBLE_EQ(s.time.dt_min, 1e-9);
  EXPECT_DOUBLE_EQ(s.fluid.density, 1000);
  EXPECT_DOUBLE_EQ(s.fluid.dp, 0.02);
  ASSERT_EQ(s.fluid.blocks.size(), 1u);
  EXPECT_EQ(s.fluid.blocks[0].kind, FluidBlockKind::Box);
  EXPECT_EQ(s.fluid.blocks[0].min, Vec3(0, 0, 0));
  EXPECT_EQ(s.fluid.blocks[0].max, Vec3(1, 0, 2));
  EXPECT_EQ(s.domain.tank.max, Vec3(4, 0, 3));
  EXPECT_FALSE(s.domain.tank.open_top);
  EXPECT_EQ(s.scheme.kernel, KernelType::WendlandC2);
  EXPECT_EQ(s.scheme.integrator, IntegratorType::Symplectic);
  ASSERT_EQ(s.probes.size(), 3u);
  EXPECT_EQ(s.probes[0].type, ProbeKind::Front);
  EXPECT_EQ(s.probes[0].axis, 0);
  EXPECT_EQ(s.probes[0].direction, 1);
  EXPECT_EQ(s.probes[1].at, Vec3(4.0, 0, 0.16));  // on the wall: allowed
  EXPECT_EQ(s.probes[2].type, ProbeKind::Elevation);
  EXPECT_DOUBLE_EQ(s.probes[2].at.x(), 2.0);
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"velocity", "pressure", "density"}));
  EXPECT_TRUE(s.bodies.empty());
}

TEST(LoadScene, AutoSoundSpeedFromColumnHeight) {
  const SceneConfig s = load_scene_from_string(kDamBreak2d);
  EXPECT_TRUE(s.fluid.sound_speed_auto);
  EXPECT_NEAR(s.fluid.sound_speed, 10 * std::sqrt(2 * 9.81 * 2.0), 1e-12);
}

// Wagner's spray root runs at (pi/2) V cot(beta): auto takes ten times it
// for a wedge (here the study's free-falling 30 deg wedge, V0 = 6.15 m/s,
// placed with its centre of mass under the surface so no fall adds to V0).
TEST(LoadScene, AutoSoundSpeedTakesAWedgesSprayRoot) {
  const std::string wedge = std::string(kMinimal2d) + R"(bodies:
  - {name: w, shape: {type: wedge, breadth: 0.5, deadrise_deg: 30}, position: [2, 0.9],
     velocity: [0, -6.15], density: 500}
)";
  const SceneConfig s = load_scene_from_string(wedge);
  const Real spray_root = 0.5 * std::numbers::pi * 6.15 / std::tan(std::numbers::pi / 6);
  EXPECT_NEAR(s.fluid.sound_speed, 10 * spray_root, 1e-9);  // 167.3 m/s, not 61.5
  // A 60 deg wedge drives the flow at 0.907 V: the body speed rules.
  const SceneConfig steep = load_scene_from_string(wedge, {"bodies[0].shape.deadrise_deg=60"});
  EXPECT_NEAR(steep.fluid.sound_speed, 10 * 6.15, 1e-9);
  // Flat (2 deg) is capped at 5 deg: (pi/2) cot(5 deg) = 17.95.
  const SceneConfig flat = load_scene_from_string(wedge, {"bodies[0].shape.deadrise_deg=2"});
  EXPECT_NEAR(flat.fluid.sound_speed,
              10 * 6.15 * 0.5 * std::numbers::pi / std::tan(5 * std::numbers::pi / 180), 1e-9);
  // A circle at the same speed: no factor.
  const SceneConfig circle =
      load_scene_from_string(wedge, {"bodies[0].shape={type: circle, radius: 0.1}"});
  EXPECT_NEAR(circle.fluid.sound_speed, 10 * 6.15, 1e-9);
}

TEST(LoadScene, ExplicitSoundSpeed) {
  const SceneConfig s = load_scene_from_string(kMinimal2d, {"fluid.sound_speed=40"});
  EXPECT_FALSE(s.fluid.sound_speed_auto);
  EXPECT_DOUBLE_EQ(s.fluid.sound_speed, 40);
}

TEST(LoadScene, DefaultsFilled) {
  const SceneConfig s = load_scene_from_string(kMinimal2d);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(s.time.output_interval, 1.0 / 50);
  EXPECT_DOUBLE_EQ(s.time.probe_interval, 1.0 / 500);
  EXPECT_DOUBLE_EQ(s.time.dt_max, 0);
  EXPECT_EQ(s.time.max_steps, 0);
  EXPECT_DOUBLE_EQ(s.fluid.density, 1000);
  EXPECT_DOUBLE_EQ(s.fluid.gamma, 7);
  EXPECT_EQ(s.domain.tank.layers, 3);  // ceil(2 * 1.5)
  EXPECT_DOUBLE_EQ(s.domain.bounds_margin, 2.0);
  EXPECT_TRUE(s.output.particles);
  EXPECT_EQ(s.scheme.preset, Preset::Modern);
  EXPECT_EQ(s.coupling.interval_steps, 1);
  EXPECT_EQ(s.coupling.engine, BodyEngineKind::Bullet);
  EXPECT_TRUE(s.collisions.enabled);
  EXPECT_TRUE(s.probes.empty());
}

TEST(LoadScene, NameDefaultsToFileStem) {
  std::string text = kMinimal2d;
  text.erase(0, text.find('\n') + 1);  // drop "name: minimal"
  const std::string path = write_scene(text, "my_tank.yaml");
  const SceneConfig s = load_scene(path);
  EXPECT_EQ(s.name, "my_tank");
  EXPECT_EQ(s.source_file, path);
}

TEST(LoadScene, FromFile) {
  const SceneConfig s = load_scene(write_scene(kDamBreak2d));
  EXPECT_EQ(s.name, "dam_break_2d");
  EXPECT_EQ(s.probes.size(), 3u);
}

TEST(LoadScene, ThreeDimensional) {
  const SceneConfig s = load_scene_from_string(R"(name: box3d
dimension: 3
time: {end: 0.5}
fluid:
  dp: 0.05
  blocks:
    - box: {min: [0, 0, 0], max: [0.5, 1, 0.6]}
      velocity: [0.1, 0, 0]
domain:
  tank: {min: [0, 0, 0], max: [2, 1, 1], open_top: true}
probes:
  - {name: h, type: elevation, x: 1.0, y: 0.5}
  - {name: p, type: pressure, at: [2, 0.5, 0.1]}
  - {name: top, type: front, axis: z, direction: min}
  - {name: h2, type: elevation, x: [1.5, 0.25]}
)");
  EXPECT_EQ(s.probes[3].at, Vec3(1.5, 0.25, 0));
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.fluid.blocks[0].max, Vec3(0.5, 1, 0.6));
  EXPECT_EQ(s.fluid.blocks[0].velocity, Vec3(0.1, 0, 0));
  EXPECT_TRUE(s.domain.tank.open_top);
  EXPECT_EQ(s.probes[0].at, Vec3(1.0, 0.5, 0));
  EXPECT_EQ(s.probes[2].axis, 2);
  EXPECT_EQ(s.probes[2].direction, -1);
  // 10 * max(sqrt(2 g 0.6), 0.1)
  EXPECT_NEAR(s.fluid.sound_speed, 10 * std::sqrt(2 * 9.81 * 0.6), 1e-12);
}

TEST(LoadScene, PolygonBlockAndWalls) {
  const SceneConfig s = load_scene_from_string(R"(dimension: 2
time: {end: 1}
fluid:
  dp: 0.02
  blocks:
    - polygon: [[0, 0], [1, 0], [0, 1]]
    - polygon: {points: [[2, 0], [3, 0], [3, 1]]}
domain:
  tank: {min: [0, 0], max: [4, 3]}
  walls:
    - [[1.5, 0], [1.5, 0.5]]
    - {points: [[2, 2], [2.5, 2], [2.5, 2.5]], closed: true, layers: 2}
)");
  ASSERT_EQ(s.fluid.blocks.size(), 2u);
  EXPECT_EQ(s.fluid.blocks[0].kind, FluidBlockKind::Polygon);
  EXPECT_EQ(s.fluid.blocks[0].points.size(), 3u);
  EXPECT_EQ(s.fluid.blocks[1].min, Vec3(2, 0, 0));
  EXPECT_EQ(s.fluid.blocks[1].max, Vec3(3, 0, 1));
  ASSERT_EQ(s.domain.walls.size(), 2u);
  EXPECT_FALSE(s.domain.walls[0].closed);
  EXPECT_EQ(s.domain.walls[0].layers, 3);
  EXPECT_TRUE(s.domain.walls[1].closed);
  EXPECT_EQ(s.domain.walls[1].layers, 2);
}

TEST(LoadScene, ShorthandForms) {
  const SceneConfig s = load_scene_from_string(kMinimal2d, {"scheme=paper", "collisions=false"});
  EXPECT_EQ(s.scheme.preset, Preset::Paper);
  EXPECT_FALSE(s.collisions.enabled);
  const SceneConfig t = load_scene_from_string(
      kMinimal2d, {"scheme.viscosity=laminar_sps", "scheme.density_diffusion=none",
                   "scheme.xsph=true", "scheme.tensile_correction={epsilon: 0.3}"});
  EXPECT_EQ(t.scheme.viscosity, ViscosityType::LaminarSps);
  EXPECT_EQ(t.scheme.diffusion, DiffusionType::None);
  EXPECT_TRUE(t.scheme.xsph);
  EXPECT_TRUE(t.scheme.tensile_correction);
  EXPECT_DOUBLE_EQ(t.scheme.tensile_epsilon, 0.3);
}

// Every scene shipped in configs/ (and configs/paper/) loads.
TEST(LoadScene, ShippedScenesLoad) {
  namespace fs = std::filesystem;
  int seen = 0;
  for (const char* sub : {"configs", "configs/paper"}) {
    const fs::path dir = fs::path(FLOATSPH_SOURCE_DIR) / sub;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      ++seen;
      try {
        load_scene(entry.path().string());
      } catch (const ConfigError& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
  RecordProperty("scenes", seen);
}

}  // namespace
}  // namespace floatsph::test
