// scene_to_json (summary.json's "scene") and scene_to_yaml (reloadable).
#include <cmath>

#include "configs/scene_loader.h"
#include "configs/scene_writer.h"
#include "scene_test_support.h"
#include "tests/json_reader.h"

namespace floatsph::test {
namespace {

const char* kBodies = R"(bodies:
  - name: wedge
    shape: {type: wedge, breadth: 0.5, deadrise_deg: 30}
    position: [2.0, 1.2]
    angle_deg: 5
    mass: 241
    velocity: [0, -6.15]
    dofs: [z]
  - name: paddle
    shape: {type: polygon, points: [[0, 0], [0.1, 0], [0.1, 0.4], [0, 0.4]]}
    position: [3.0, 1.5]
    density: 800
    center_of_mass: [0.05, 0.2]
    inertia: 0.7
    motion: prescribed
    prescribed: {type: table, table: [[0, 0, -1], [0.5, 0, -0.5]]}
  - name: float
    shape: {type: circle, radius: 0.1}
    position: [1.5, 1.1]
    density: 500
    motion: prescribed
    prescribed: {type: sinusoid, amplitude: [0, 0.05], period: 1.5, phase: 0.1}
    shell: {placement: lattice, layers: 2}
moorings:
  - {name: m1, body: float, anchor: [1.5, 0], fairlead: [0, -0.1], law: study, k1: 10, k2: 100, d1: 0.02}
  - {name: m2, body: float, anchor: [1.4, 0], fairlead: [0, -0.1], law: linear, k1: 10}
joints:
  - {name: j, body: wedge, other: paddle, pivot: [2.5, 1.3], stiffness: 1}
probes:
  - {name: p, type: pressure, at: [4.0, 0.16]}
  - {name: h, type: elevation, x: 2.0}
  - {name: f, type: front, axis: x, direction: "-"}
  - {name: ke, type: kinetic_energy}
)";

std::string full_scene() {
  return std::string(kMinimal2d) + kBodies;
}

TEST(Writer, JsonParsesAndHoldsResolvedValues) {
  const SceneConfig s = load_scene(write_scene(kDamBreak2d), {"scheme.preset=paper"});
  const std::string text = scene_to_json(s);
  Json j;
  ASSERT_NO_THROW(j = parse_json(text)) << text;
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("name").get<std::string>(), "dam_break_2d");
  EXPECT_EQ(j.at("dimension").get<double>(), 2);
  EXPECT_EQ(j.at("gravity").size(), 2u);
  EXPECT_DOUBLE_EQ(j.at("gravity").at(1).get<double>(), -9.81);
  EXPECT_DOUBLE_EQ(j.at("fluid").at("dp").get<double>(), 0.02);
  EXPECT_TRUE(j.at("fluid").at("sound_speed_auto").get<bool>());
  EXPECT_DOUBLE_EQ(j.at("fluid").at("sound_speed").get<double>(), s.fluid.sound_speed);
  // The file set modern keys explicitly; the preset fills only what it did not set.
  EXPECT_EQ(j.at("scheme").at("preset").get<std::string>(), "paper");
  EXPECT_EQ(j.at("scheme").at("kernel").get<std::string>(), "wendland_c2");
  EXPECT_DOUBLE_EQ(j.at("scheme").at("h_over_dp").get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j.at("scheme").at("smoothing_length").get<double>(), 0.03);
  EXPECT_EQ(j.at("scheme").at("shepard_every").get<double>(), 30);
  EXPECT_TRUE(j.at("scheme").at("xsph").at("enabled").get<bool>());
  EXPECT_EQ(j.at("coupling").at("interval_steps").get<double>(), 10);
  EXPECT_EQ(j.at("coupling").at("force").get<std::string>(), "pressure_integration");
  EXPECT_EQ(j.at("domain").at("tank").at("layers").get<double>(), 3);
  EXPECT_EQ(j.at("probes").size(), 3u);
  EXPECT_EQ(j.at("probes").at(1).at("at").at(0).get<double>(), 4.0);
  EXPECT_EQ(j.at("overrides").at(0).get<std::string>(), "scheme.preset=paper");
  EXPECT_TRUE(j.contains("source_file"));
  EXPECT_TRUE(j.at("bodies").is_array());
}

TEST(Writer, JsonCoefhResolved) {
  const SceneConfig s = load_scene_from_string(kMinimal2d, {"scheme.coefh=0.92"});
  const Json j = parse_json(scene_to_json(s));
  EXPECT_NEAR(j.at("scheme").at("h_over_dp").get<double>(), 0.92 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(j.at("scheme").at("coefh").get<double>(), 0.92, 1e-15);
}

TEST(Writer, JsonWithBodies) {
  const SceneConfig s = load_scene_from_string(full_scene());
  const std::string text = scene_to_json(s);
  Json j;
  ASSERT_NO_THROW(j = parse_json(text)) << text;
  const Json& wedge = j.at("bodies").at(0);
  EXPECT_EQ(wedge.at("shape").at("type").get<std::string>(), "wedge");
  EXPECT_DOUBLE_EQ(wedge.at("mass").get<double>(), 241);
  EXPECT_TRUE(wedge.at("mass_given").get<bool>());
  EXPECT_GT(wedge.at("density").get<double>(), 0);
  EXPECT_EQ(wedge.at("orientation").at("quaternion").size(), 4u);
  EXPECT_EQ(wedge.at("dofs").size(), 1u);
  EXPECT_EQ(j.at("bodies").at(1).at("prescribed").at("table").at(1).size(), 3u);
  EXPECT_DOUBLE_EQ(j.at("bodies").at(1).at("inertia").get<double>(), 0.7);
  EXPECT_EQ(j.at("moorings").at(1).at("law").get<std::string>(), "linear");
  EXPECT_FALSE(j.at("moorings").at(1).contains("k2"));
  EXPECT_EQ(j.at("joints").at(0).at("other").get<std::string>(), "paddle");
  EXPECT_EQ(j.at("probes").at(2).at("direction").get<std::string>(), "min");
}

TEST(Writer, JsonEscapesText) {
  SceneConfig s = load_scene_from_string(kMinimal2d);
  s.name = "quote \" back \\ tab \t";
  EXPECT_NO_THROW(parse_json(scene_to_json(s)));
}

// scene_to_yaml reads back to the same resolved scene.
void expect_round_trip(const SceneConfig& first) {
  const std::string yaml = scene_to_yaml(first);
  SceneConfig second;
  ASSERT_NO_THROW(second = load_scene_from_string(yaml)) << yaml;
  second.source_file = first.source_file;
  second.overrides = first.overrides;
  EXPECT_EQ(scene_to_json(first), scene_to_json(second)) << yaml;
}

TEST(Writer, YamlRoundTrip2d) {
  expect_round_trip(load_scene_from_string(kDamBreak2d));
  expect_round_trip(load_scene_from_string(kMinimal2d, {"scheme.coefh=0.9"}));
  expect_round_trip(load_scene_from_string(full_scene(), {"scheme.preset=paper"}));
}

TEST(Writer, YamlRoundTrip3d) {
  expect_round_trip(load_scene_from_string(R"(dimension: 3
time: {end: 1}
fluid:
  dp: 0.05
  sound_speed: 30
  blocks: [{box: {min: [0, 0, 0], max: [2, 1, 0.5]}}]
domain:
  tank: {min: [0, 0, 0], max: [2, 1, 1.5], open_top: true}
bodies:
  - {name: c, shape: {type: cylinder, radius: 0.1, length: 0.4}, position: [1.0, 0.5, 1],
     mass: 5, orientation: [10, 20, 30], inertia: [[1, 0.1, 0], [0.1, 1, 0], [0, 0, 1]],
     angular_velocity: [0, 0, 1], dofs: [z, rx]}
joints:
  - {name: hinge, body: c, pivot: [1, 0.5, 1.05], axis: [1, 0, 0]}
probes:
  - {name: h, type: elevation, x: 1.0, y: 0.5}
)"));
}

}  // namespace
}  // namespace floatsph::test
