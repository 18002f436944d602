// --set overrides: scalars, nested keys, list indices, and their errors.
#include "configs/scene_loader.h"
#include "scene_test_support.h"

namespace floatsph::test {
namespace {

TEST(Overrides, Scalar) {
  const SceneConfig s = load_scene_from_string(kDamBreak2d, {"fluid.dp=0.01"});
  EXPECT_DOUBLE_EQ(s.fluid.dp, 0.01);
}

TEST(Overrides, PresetSwitch) {
  const SceneConfig s = load_scene(write_scene(kMinimal2d), {"scheme.preset=paper"});
  EXPECT_EQ(s.scheme.kernel, KernelType::CubicSpline);
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"scheme.preset=paper"}));
}

TEST(Overrides, NestedKeyCreatedWhenMissing) {
  const SceneConfig s =
      load_scene_from_string(kMinimal2d, {"scheme.viscosity.nu=8e-7", "time.dt_max=0.001"});
  EXPECT_DOUBLE_EQ(s.scheme.nu, 8e-7);
  EXPECT_DOUBLE_EQ(s.time.dt_max, 0.001);
}

TEST(Overrides, ListIndexBrackets) {
  const SceneConfig s = load_scene_from_string(kDamBreak2d, {"fluid.blocks[0].box.max=[1,2.5]"});
  EXPECT_EQ(s.fluid.blocks[0].max, Vec3(1, 0, 2.5));
}

TEST(Overrides, ListIndexDotted) {
  const SceneConfig s = load_scene_from_string(
      kDamBreak2d, {"fluid.blocks.0.box.max=[0.5, 1]", "probes.1.at=[3.9, 0.2]"});
  EXPECT_EQ(s.fluid.blocks[0].max, Vec3(0.5, 0, 1));
  EXPECT_EQ(s.probes[1].at, Vec3(3.9, 0, 0.2));
}

TEST(Overrides, WholeListOrMap) {
  const SceneConfig s =
      load_scene_from_string(kDamBreak2d, {"probes=[{name: m, type: mass}]", "time={end: 2}"});
  ASSERT_EQ(s.probes.size(), 1u);
  EXPECT_EQ(s.probes[0].type, ProbeKind::Mass);
  EXPECT_DOUBLE_EQ(s.time.end, 2);
  EXPECT_DOUBLE_EQ(s.time.output_interval, 2.0 / 50);  // the old one went with the map
}

TEST(Overrides, AppliedInOrder) {
  const SceneConfig s = load_scene_from_string(kMinimal2d, {"fluid.dp=0.05", "fluid.dp=0.04"});
  EXPECT_DOUBLE_EQ(s.fluid.dp, 0.04);
}

TEST(Overrides, UnknownKeyIsAnError) {
  const ConfigError e = load_error(kMinimal2d, {"scheme.cfll=0.1"});
  EXPECT_CONTAINS(
      e.what(), "scene.yaml: --set scheme.cfll: unknown key 'cfll' in scheme; did you mean 'cfl'?");
  EXPECT_EQ(e.key(), "scheme.cfll");
  EXPECT_EQ(e.line(), 0);
}

TEST(Overrides, UnknownTopLevelKeyIsAnError) {
  const ConfigError e = load_error(kMinimal2d, {"fluids.dp=0.01"});
  EXPECT_CONTAINS(e.what(), "unknown key 'fluids' at the top level; did you mean 'fluid'?");
  EXPECT_CONTAINS(e.what(), "--set");
}

TEST(Overrides, BadValueNamesTheOverride) {
  const ConfigError e = load_error(kMinimal2d, {"fluid.dp=-1"});
  EXPECT_CONTAINS(e.what(), "scene.yaml: --set fluid.dp: must be > 0 (got -1)");
}

TEST(Overrides, IndexOutOfRange) {
  const ConfigError e = load_error(kMinimal2d, {"fluid.blocks[3].box.max=[1, 1]"});
  EXPECT_CONTAINS(e.what(),
                  "--set fluid.blocks[3]: index 3 is out of range (fluid.blocks has 1 entries)");
}

TEST(Overrides, Malformed) {
  EXPECT_CONTAINS(load_error(kMinimal2d, {"fluid.dp"}).what(), "expected key.path=value");
  EXPECT_CONTAINS(load_error(kMinimal2d, {"=3"}).what(), "expected key.path=value");
  EXPECT_CONTAINS(load_error(kMinimal2d, {"fluid.dp="}).what(), "needs a value after '='");
  EXPECT_CONTAINS(load_error(kMinimal2d, {"fluid..dp=1"}).what(), "bad key path");
  EXPECT_CONTAINS(load_error(kMinimal2d, {"fluid.=1"}).what(), "bad key path");
  EXPECT_CONTAINS(load_error(kMinimal2d, {".fluid=1"}).what(), "bad key path");
  EXPECT_CONTAINS(load_error(kMinimal2d, {"fluid.blocks[x]=1"}).what(), "is not a number");
  EXPECT_CONTAINS(load_error(kMinimal2d, {"fluid.dp=[1,"}).what(), "cannot read the value");
}

TEST(Overrides, IntoAShortForm) {
  // "scheme: paper" in the file; --set scheme.cfl expands it to {preset: paper, cfl: ...}.
  const std::string text = std::string(kMinimal2d) + "scheme: paper\ncollisions: false\n";
  const SceneConfig s =
      load_scene_from_string(text, {"scheme.cfl=0.1", "scheme.viscosity.nu=2e-6"});
  EXPECT_EQ(s.scheme.preset, Preset::Paper);
  EXPECT_DOUBLE_EQ(s.scheme.cfl, 0.1);
  EXPECT_DOUBLE_EQ(s.scheme.nu, 2e-6);
  const SceneConfig t = load_scene_from_string(
      text, {"scheme.viscosity=laminar", "scheme.viscosity.nu=3e-6", "collisions.enabled=true"});
  EXPECT_EQ(t.scheme.viscosity, ViscosityType::Laminar);
  EXPECT_DOUBLE_EQ(t.scheme.nu, 3e-6);
  EXPECT_TRUE(t.collisions.enabled);
}

TEST(Overrides, PathThroughAValue) {
  const ConfigError e = load_error(kMinimal2d, {"fluid.dp.x=1"});
  EXPECT_CONTAINS(e.what(), "fluid.dp is a single value, not a map or a list");
}

TEST(Overrides, KeyOnAList) {
  const ConfigError e = load_error(kMinimal2d, {"fluid.blocks.box=1"});
  EXPECT_CONTAINS(e.what(), "fluid.blocks is a list; use an index");
}

TEST(Overrides, FileLinesStayForUntouchedKeys) {
  // An override elsewhere does not disturb the line numbers of the file.
  const std::string text = edited(kMinimal2d, "dp: 0.02", "dp: -0.02");
  const ConfigError e = load_error(text, {"time.end=2"});
  EXPECT_CONTAINS(e.what(), "scene.yaml:5: fluid.dp: must be > 0 (got -0.02)");
}

}  // namespace
}  // namespace floatsph::test
