// Scene warnings (configs/scene_warnings.h): outside the stable or accurate
// range a valid scene loads, with a line that names the key and its line.
#include "configs/scene_loader.h"
#include "configs/scene_warnings.h"
#include "scene_test_support.h"

namespace floatsph::test {
namespace {

TEST(Warnings, NoneForTheDefaults) {
  EXPECT_TRUE(load_scene_from_string(kDamBreak2d).warnings.empty());
}

TEST(Warnings, CflAboveTheStableRangeNamesItsLine) {
  const std::string text = std::string(kMinimal2d) + "scheme: {preset: modern, cfl: 0.6}\n";
  const SceneConfig s = load_scene_from_string(text, {}, "scene.yaml");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("scene.yaml:10: scheme.cfl: 0.6 is above 0.5"), std::string::npos)
      << s.warnings[0];
  // At the limit: no warning.
  EXPECT_TRUE(load_scene_from_string(text, {"scheme.cfl=0.5"}).warnings.empty());
}

TEST(Warnings, SoundSpeedBelowTenTimesTheDrivenFlow) {
  // A 30 deg wedge at 2 m/s drives its spray root at 5.44 m/s: c0 = 40 is
  // 7.3 times that; auto would give 54.4 m/s.
  const std::string text = std::string(kMinimal2d) + R"(bodies:
  - {name: w, shape: {type: wedge, breadth: 0.4, deadrise_deg: 30}, position: [2, 0.9],
     motion: prescribed, velocity: [0, -2], density: 500}
)";
  const SceneConfig s = load_scene_from_string(text, {"fluid.sound_speed=40"});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("fluid.sound_speed: 40 m/s is 7.35 times"), std::string::npos)
      << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("auto gives 54.4 m/s"), std::string::npos) << s.warnings[0];
  EXPECT_TRUE(load_scene_from_string(text, {"fluid.sound_speed=60"}).warnings.empty());
  EXPECT_TRUE(load_scene_from_string(text).warnings.empty());  // auto
}

TEST(Warnings, WaveDepthNotAWholeNumberOfDp) {
  // configs/wave_response_box_2d.yaml: 0.25 m of water is 12.5 layers of
  // dp 0.02; the lattice fills 13 (0.26 m), and the paddle's theory and the
  // analyses would take 0.25 m.
  const std::string path = std::string(FLOATSPH_SOURCE_DIR) + "/configs/wave_response_box_2d.yaml";
  const SceneConfig s = load_scene(path, {"fluid.dp=0.02"});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("wave_response_box_2d.yaml:"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("waves.depth: 0.25 m above the floor, but the fluid stands 0.26 m "
                               "deep (13 layers of dp = 0.02 m)"),
            std::string::npos)
      << s.warnings[0];
  // 10 and 20 layers: none.
  EXPECT_TRUE(load_scene(path, {"fluid.dp=0.025"}).warnings.empty());
  EXPECT_TRUE(load_scene(path, {"fluid.dp=0.0125"}).warnings.empty());
  // A radiation scene (damping zones, no waves section): the block's top.
  const std::string radiation = std::string(FLOATSPH_SOURCE_DIR) + "/configs/radiation_box_2d.yaml";
  const SceneConfig r = load_scene(radiation, {"fluid.dp=0.02"});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("fluid.blocks: the highest top, 0.25 m above the floor, but the "
                               "fluid stands 0.26 m deep"),
            std::string::npos)
      << r.warnings[0];
  EXPECT_TRUE(load_scene(radiation).warnings.empty());
  EXPECT_TRUE(load_scene(radiation, {"fluid.dp=0.025"}).warnings.empty());
}

}  // namespace
}  // namespace floatsph::test
