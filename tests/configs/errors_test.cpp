// Bad scenes: each gives a message naming the file, line and key path.
#include "configs/edit_distance.h"
#include "configs/scene_loader.h"
#include "scene_test_support.h"

namespace floatsph::test {
namespace {

TEST(Errors, MinimalSceneIsValid) {
  EXPECT_NO_THROW(load_scene(write_scene(kMinimal2d)));
}

TEST(Errors, NegativeDp) {
  const ConfigError e = load_error(edited(kMinimal2d, "dp: 0.02", "dp: -0.01"));
  EXPECT_CONTAINS(e.what(), "scene.yaml:5: fluid.dp: must be > 0 (got -0.01)");
  EXPECT_EQ(e.key(), "fluid.dp");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.detail(), "must be > 0 (got -0.01)");
}

TEST(Errors, ZeroDp) {
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dp: 0.02", "dp: 0")).what(),
                  "scene.yaml:5: fluid.dp: must be > 0 (got 0)");
}

TEST(Errors, UnknownKeySuggestsNearest) {
  const ConfigError e = load_error(edited(kMinimal2d, "  dp: 0.02", "  densty: 1000\n  dp: 0.02"));
  EXPECT_CONTAINS(e.what(), "scene.yaml:5: unknown key 'densty' in fluid; did you mean 'density'?");
  EXPECT_EQ(e.key(), "fluid.densty");
  EXPECT_EQ(e.line(), 5);
}

TEST(Errors, UnknownKeyFarFromAnyListsAllowed) {
  const ConfigError e =
      load_error(edited(kMinimal2d, "time: {end: 1}", "time: {end: 1, zzzzzzzz: 2}"));
  EXPECT_CONTAINS(e.what(), "scene.yaml:3: unknown key 'zzzzzzzz' in time; allowed keys: end, ");
}

TEST(Errors, UnknownKeyInListEntry) {
  const ConfigError e =
      load_error(edited(kMinimal2d, "max: [1, 1]}", "max: [1, 1]}\n      velcity: [0, 0]"));
  EXPECT_CONTAINS(
      e.what(), "scene.yaml:8: unknown key 'velcity' in fluid.blocks[0]; did you mean 'velocity'?");
}

TEST(Errors, UnknownTopLevelKey) {
  const ConfigError e = load_error(std::string(kMinimal2d) + "probs: []\n");
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:10: unknown key 'probs' at the top level; did you mean 'probes'?");
}

TEST(Errors, WrongTypeNamesExpectedType) {
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dp: 0.02", "dp: small")).what(),
                  "scene.yaml:5: fluid.dp: expected a number (got small)");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dimension: 2", "dimension: two")).what(),
                  "scene.yaml:2: dimension: expected an integer (got two)");
  EXPECT_CONTAINS(load_error(std::string(kMinimal2d) + "output: {particles: maybe}\n").what(),
                  "scene.yaml:10: output.particles: expected true or false (got maybe)");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "time: {end: 1}", "time: [1]")).what(),
                  "scene.yaml:3: time: expected a map of keys (got [1])");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "    - box: {min: [0, 0], max: [1, 1]}", "    box")).what(),
      "scene.yaml:7: fluid.blocks: expected a list");
}

TEST(Errors, DimensionMustBe2Or3) {
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dimension: 2", "dimension: 4")).what(),
                  "scene.yaml:2: dimension: must be 2 or 3 (got 4)");
}

TEST(Errors, MissingRequiredKeys) {
  std::string no_dim = edited(kMinimal2d, "dimension: 2\n", "");
  EXPECT_CONTAINS(load_error(no_dim).what(), "missing required key 'dimension' at the top level");
  EXPECT_EQ(load_error(no_dim).key(), "dimension");

  const ConfigError dp = load_error(edited(kMinimal2d, "  dp: 0.02\n", ""));
  EXPECT_CONTAINS(dp.what(), "scene.yaml:5: missing required key 'dp' in fluid");
  EXPECT_EQ(dp.key(), "fluid.dp");

  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "  blocks:\n    - box: {min: [0, 0], max: [1, 1]}\n", ""))
          .what(),
      "missing required key 'blocks' in fluid");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "  tank: {min: [0, 0], max: [4, 3]}\n", "  bounds_margin: 1\n"))
          .what(),
      "scene.yaml:9: missing required key 'tank' in domain");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "time: {end: 1}", "time: {output_interval: 0.1}")).what(),
      "scene.yaml:3: missing required key 'end' in time");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "time: {end: 1}\n", "")).what(),
                  "missing required key 'time' at the top level");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "    - box: {min: [0, 0], max: [1, 1]}",
                                    "    - box: {min: [0, 0]}"))
                      .what(),
                  "scene.yaml:7: missing required key 'max' in fluid.blocks[0].box");
}

TEST(Errors, NoFluidBlocks) {
  const ConfigError e = load_error(
      edited(kMinimal2d, "  blocks:\n    - box: {min: [0, 0], max: [1, 1]}", "  blocks: []"));
  EXPECT_CONTAINS(e.what(), "scene.yaml:6: fluid.blocks: needs at least one fluid block (got [])");
}

TEST(Errors, FluidBlockOutsideTank) {
  const ConfigError e = load_error(edited(kMinimal2d, "max: [1, 1]}", "max: [1, 3.5]}"));
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:7: fluid.blocks[0]: fluid block is outside the tank interior "
                  "(z from 0 to 3.5, tank z from 0 to 3)");
}

TEST(Errors, FluidBlockMinAboveMax) {
  const ConfigError e = load_error(edited(kMinimal2d, "max: [1, 1]}", "max: [1, -1]}"));
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:7: fluid.blocks[0].box.max: must be above min in every coordinate");
}

TEST(Errors, OverlappingBoxes) {
  const ConfigError e = load_error(edited(
      kMinimal2d, "max: [1, 1]}", "max: [1, 1]}\n    - box: {min: [0.5, 0.5], max: [2, 2]}"));
  EXPECT_CONTAINS(e.what(), "scene.yaml:8: fluid.blocks[1]: fluid block overlaps fluid block 0");
}

TEST(Errors, TouchingBoxesAreFine) {
  EXPECT_NO_THROW(load_scene_from_string(
      edited(kMinimal2d, "max: [1, 1]}", "max: [1, 1]}\n    - box: {min: [1, 0], max: [2, 1]}")));
}

TEST(Errors, PolygonOverlap) {
  // A triangle whose corner enters the box; bounding boxes overlap in both cases.
  const std::string overlapping = edited(
      kMinimal2d, "max: [1, 1]}", "max: [1, 1]}\n    - polygon: [[0.8, 0.8], [2, 0.8], [2, 2]]");
  EXPECT_CONTAINS(load_error(overlapping).what(),
                  "fluid.blocks[1]: fluid block overlaps fluid block 0");
  const std::string apart = edited(kMinimal2d, "max: [1, 1]}",
                                   "max: [1, 1]}\n    - polygon: [[0.9, 1.5], [2, 0.1], [2, 2]]");
  EXPECT_NO_THROW(load_scene_from_string(apart));
}

TEST(Errors, PolygonTooFewPoints) {
  const ConfigError e = load_error(edited(kMinimal2d, "    - box: {min: [0, 0], max: [1, 1]}",
                                          "    - polygon: [[0, 0], [1, 1]]"));
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:7: fluid.blocks[0].polygon: a polygon needs at least 3 points");
}

TEST(Errors, ProbeOutsideDomain) {
  const ConfigError e = load_error(std::string(kMinimal2d) +
                                   "probes:\n  - {name: p, type: pressure, at: [4.5, 0.2]}\n");
  EXPECT_CONTAINS(
      e.what(),
      "scene.yaml:11: probes[0].at: probe 'p' is outside the domain (x = 4.5, tank x from 0 to 4");
  const ConfigError h =
      load_error(std::string(kMinimal2d) + "probes:\n  - {name: h, type: elevation, x: -1}\n");
  EXPECT_CONTAINS(h.what(), "scene.yaml:11: probes[0].x: probe 'h' is outside the domain");
}

TEST(Errors, ProbeWithinOneDpOfTheWallIsFine) {
  EXPECT_NO_THROW(load_scene_from_string(
      std::string(kMinimal2d) + "probes:\n  - {name: p, type: pressure, at: [4.02, 0.2]}\n"));
  EXPECT_NO_THROW(load_scene_from_string(
      std::string(kMinimal2d) + "probes:\n  - {name: p, type: pressure, at: [4.0, 0.0]}\n"));
}

TEST(Errors, ProbeKeysPerType) {
  const ConfigError e =
      load_error(std::string(kMinimal2d) + "probes:\n  - {name: p, type: pressure, x: 2}\n");
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:11: probes[0].x: key 'x' does not apply to a pressure probe (it "
                  "takes: name, type, at)");
  const ConfigError a =
      load_error(std::string(kMinimal2d) + "probes:\n  - {type: front, axis: y}\n");
  EXPECT_CONTAINS(a.what(), "probes[0].axis: unknown value 'y' (allowed: x, z)");
}

TEST(Errors, VectorLengthMustMatchDimension) {
  const ConfigError e = load_error(edited(kMinimal2d, "max: [1, 1]}", "max: [1, 0.5, 1]}"));
  EXPECT_CONTAINS(
      e.what(),
      "scene.yaml:7: fluid.blocks[0].box.max: expected [x, z] (2 numbers in 2D), got 3 entries");
  const ConfigError g =
      load_error(edited(kMinimal2d, "dimension: 2", "dimension: 2\ngravity: [0, 0, -9.81]"));
  EXPECT_CONTAINS(g.what(),
                  "scene.yaml:3: gravity: expected [x, z] (2 numbers in 2D), got 3 entries");
  const ConfigError three = load_error(edited(kMinimal2d, "dimension: 2", "dimension: 3"));
  EXPECT_CONTAINS(three.what(), "expected [x, y, z] (3 numbers in 3D), got 2 entries");
}

TEST(Errors, TimeValues) {
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "time: {end: 1}", "time: {end: 0}")).what(),
                  "scene.yaml:3: time.end: must be > 0 (got 0)");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "time: {end: 1}", "time: {end: -2}")).what(),
                  "time.end: must be > 0 (got -2)");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "time: {end: 1}", "time: {end: 1, output_interval: 0}")).what(),
      "scene.yaml:3: time.output_interval: must be > 0 (got 0)");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "time: {end: 1}", "time: {end: 1, probe_interval: -0.1}"))
          .what(),
      "scene.yaml:3: time.probe_interval: must be > 0 (got -0.1)");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "time: {end: 1}", "time: {end: 1, dt_min: 0}")).what(),
      "time.dt_min: must be > 0");
}

TEST(Errors, EnumListsAllowedValues) {
  const ConfigError e = load_error(std::string(kMinimal2d) + "scheme: {kernel: wendland}\n");
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:10: scheme.kernel: unknown value 'wendland' (allowed: wendland_c2, "
                  "cubic_spline); did you mean 'wendland_c2'?");
  const ConfigError v =
      load_error(std::string(kMinimal2d) + "scheme:\n  viscosity: {model: sps}\n");
  EXPECT_CONTAINS(
      v.what(),
      "scene.yaml:11: scheme.viscosity.model: unknown value 'sps' (allowed: artificial, "
      "laminar, laminar_sps, none)");
  const ConfigError p = load_error(std::string(kMinimal2d) + "scheme: {preset: classic}\n");
  EXPECT_CONTAINS(p.what(), "scheme.preset: unknown value 'classic' (allowed: modern, paper)");
}

TEST(Errors, SchemeRanges) {
  EXPECT_CONTAINS(load_error(std::string(kMinimal2d) + "scheme: {cfl: 2}\n").what(),
                  "scene.yaml:10: scheme.cfl: must be > 0 and <= 1 (got 2)");
  EXPECT_CONTAINS(load_error(std::string(kMinimal2d) + "scheme: {h_over_dp: 0.1}\n").what(),
                  "scheme.h_over_dp: must be between 0.5 and 4 (got 0.1)");
  EXPECT_CONTAINS(load_error(std::string(kMinimal2d) + "scheme: {shepard_every: -1}\n").what(),
                  "scheme.shepard_every: must be >= 0 (0 = off) (got -1)");
  EXPECT_CONTAINS(load_error(std::string(kMinimal2d) +
                             "scheme:\n  viscosity: {model: artificial, boundary_factor: 2}\n")
                      .what(),
                  "scene.yaml:11: scheme.viscosity.boundary_factor: must be in [0, 1] (got 2)");
  EXPECT_CONTAINS(
      load_error(std::string(kMinimal2d) + "scheme:\n  shifting: {surface_threshold: 3}\n").what(),
      "scene.yaml:11: scheme.shifting.surface_threshold: must be > 0 and < the dimension (2) (got "
      "3)");
}

TEST(Errors, DuplicateKey) {
  const ConfigError e = load_error(edited(kMinimal2d, "  dp: 0.02", "  dp: 0.02\n  dp: 0.03"));
  EXPECT_CONTAINS(e.what(), "scene.yaml:6: duplicate key 'dp' in fluid");
}

TEST(Errors, DuplicateProbeNames) {
  const ConfigError e =
      load_error(std::string(kMinimal2d) +
                 "probes:\n  - {name: m, type: mass}\n  - {name: m, type: kinetic_energy}\n");
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:12: probes[1].name: duplicate probe name 'm' (also probes[0])");
}

TEST(Errors, MissingFile) {
  try {
    load_scene("/nonexistent/dir/scene.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent/dir/scene.yaml: no such scene file");
  }
}

TEST(Errors, MalformedYaml) {
  const ConfigError e = load_error("name: x\ndimension: 2\nfluid: {dp: [0.1\n");
  EXPECT_CONTAINS(e.what(), "scene.yaml:");
  EXPECT_CONTAINS(e.what(), "malformed YAML");
  const ConfigError tab = load_error("name: x\n  dimension: 2\n");
  EXPECT_CONTAINS(tab.what(), "scene.yaml:2: malformed YAML");
}

TEST(Errors, EmptyFile) {
  EXPECT_CONTAINS(load_error("").what(), "scene.yaml: the scene is empty");
  EXPECT_CONTAINS(load_error("just text\n").what(), "expected a map of keys (got just text)");
}

// Found by tools/fuzz.py yaml: a message is one line, whatever the value.
TEST(Errors, MessageIsOneLineAndBounded) {
  // A list where the scene's map belongs, and a nested map as a number:
  // shown on one line (yaml-cpp's emitter writes nested values in block
  // style, one line each, unless told).
  EXPECT_CONTAINS(load_error("- 1\n- 2\n").what(),
                  "scene.yaml:1: expected a map of keys (got [1, 2])");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dp: 0.02", "dp: {a: [1, {b: 2}]}")).what(),
                  "scene.yaml:5: fluid.dp: expected a number (got {a: [1, {b: 2}]})");
  // A block scalar's newlines and a control character are escaped.
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dp: 0.02", "dp: |\n    1\n    2")).what(),
                  "scene.yaml:5: fluid.dp: expected a number (got 1\\n2\\n)");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "  dp: 0.02", std::string("  d\x01p: 0.02"))).what(),
      "scene.yaml:5: unknown key 'd\\x01p' in fluid");
  // An alias bomb (10^11 leaves if expanded) as a number: refused at once
  // with the value cut after 200 characters.
  std::string bomb = "[&a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";
  for (int k = 1; k <= 10; ++k) {
    bomb += ", &a" + std::to_string(k) + " [";
    for (int j = 0; j < 10; ++j) bomb += (j ? ", *a" : "*a") + std::to_string(k - 1);
    bomb += "]";
  }
  bomb += "]";
  const ConfigError e = load_error(edited(kMinimal2d, "dp: 0.02", "dp: " + bomb));
  const std::string m = e.what();
  EXPECT_CONTAINS(m, "scene.yaml:5: fluid.dp: expected a number (got [");
  EXPECT_EQ(m.find('\n'), std::string::npos);
  EXPECT_LT(m.size(), 400u) << m;
}

TEST(Errors, DeepNestingNamesTheDepth) {
  const std::string deep = std::string(5000, '[') + std::string(5000, ']');
  const ConfigError e = load_error(edited(kMinimal2d, "dp: 0.02", "dp: " + deep));
  EXPECT_CONTAINS(e.what(), "scene.yaml:5: malformed YAML: lists or maps nested ");
  EXPECT_CONTAINS(e.what(), " deep, more than the parser takes");
}

// Found by tools/fuzz.py yaml: dp = 1e308 overflowed the wall layers to
// infinity and the lattice loop ran for ever (as would a tiny dp, and the
// polygon overlap sampling at dp / 2); the dt_min check named no line.
TEST(Errors, ResolutionAgainstTheTank) {
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dp: 0.02", "dp: 1e308")).what(),
                  "scene.yaml:5: fluid.dp: must be smaller than the tank's smallest side 3 m "
                  "(got 1e+308)");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dp: 0.02", "dp: 3")).what(),
                  "scene.yaml:5: fluid.dp: must be smaller than the tank's smallest side 3 m");
  // The 1 m x 1 m block at 1e-6 m: 1e12 lattice nodes (the walls add 4e7).
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "dp: 0.02", "dp: 1e-6")).what(),
                  "scene.yaml:5: fluid.dp: the scene would hold about 1e+12 particles (blocks "
                  "and tank walls) at dp = 1e-06 m, more than 1e+09");
  EXPECT_CONTAINS(load_error(edited(kMinimal2d, "tank: {min: [0, 0], max: [4, 3]}",
                                    "tank: {min: [-1e308, 0], max: [1e308, 3]}"))
                      .what(),
                  "scene.yaml:9: domain.tank: the tank's extent is not a finite number");
  // A first time step below dt_min names the key that made it small.
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "dp: 0.02", "dp: 0.02\n  sound_speed: 1e20")).what(),
      "scene.yaml:6: fluid.sound_speed: the estimated time step 6e-23 s");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "time: {end: 1}", "time: {end: 1, dt_min: 1}")).what(),
      "scene.yaml:3: time.dt_min: the estimated time step ");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "dimension: 2", "dimension: 2\ngravity: [0, -1e30]")).what(),
      "scene.yaml:6: fluid.dp: the estimated time step ");
}

TEST(Errors, SoundSpeedAutoWithNothingMoving) {
  const ConfigError e =
      load_error(edited(kMinimal2d, "dimension: 2", "dimension: 2\ngravity: [0, 0]"));
  EXPECT_CONTAINS(e.what(), "fluid.sound_speed: auto cannot derive a sound speed");
  EXPECT_CONTAINS(
      load_error(edited(kMinimal2d, "dp: 0.02", "dp: 0.02\n  sound_speed: fast")).what(),
      "scene.yaml:6: fluid.sound_speed: expected a number (m/s) or auto (got fast)");
}

TEST(EditDistance, Basics) {
  EXPECT_EQ(edit_distance("densty", "density"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(nearest_word("densty", {"dp", "density", "blocks"}), "density");
  EXPECT_EQ(nearest_word("qqqqqqqq", {"dp", "density"}), "");
}

}  // namespace
}  // namespace floatsph::test
