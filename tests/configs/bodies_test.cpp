// Bodies, moorings, joints and coupling keys (issue 3, item 7).
#include <cmath>
#include <numbers>

#include "configs/scene_loader.h"
#include "scene_test_support.h"

namespace floatsph::test {
namespace {

constexpr double kPi = std::numbers::pi;

// The minimal scene plus the issue's body example. Lines: 10 bodies,
// 11 "- name: box", 12 shape, 13 position, 14 angle_deg, 15 density,
// 16 motion, 17 velocity, 18 dofs, 19 contact, 20 moorings, 21-22 line1,
// 23 coupling.
const std::string kWithBody = std::string(kMinimal2d) + R"(bodies:
  - name: box
    shape: {type: box, size: [0.3, 0.2]}
    position: [2.0, 0.5]
    angle_deg: 0
    density: 500
    motion: free
    velocity: [0.0, 0.0]
    dofs: [x, z, ry]
    contact: {restitution: 0.2, friction: 0.5}
moorings:
  - {name: line1, body: box, anchor: [1.5, 0.0], fairlead: [-0.15, -0.1],
     law: bilinear, k1: 100, k2: 1000, d1: 0.05, rest_length: 0.4}
coupling: {interval_steps: 1, force: pairwise}
)";

TEST(Bodies, IssueExampleLoads) {
  const SceneConfig s = load_scene_from_string(kWithBody);
  ASSERT_EQ(s.bodies.size(), 1u);
  const BodyConfig& b = s.bodies[0];
  EXPECT_EQ(b.name, "box");
  EXPECT_EQ(b.shape.type, ShapeType::Box);
  EXPECT_EQ(b.shape.size, Vec3(0.3, 0, 0.2));
  EXPECT_EQ(b.position, Vec3(2.0, 0, 0.5));
  EXPECT_DOUBLE_EQ(b.density, 500);
  EXPECT_FALSE(b.mass_given);
  EXPECT_NEAR(b.mass, 500 * 0.3 * 0.2, 1e-12);
  EXPECT_EQ(b.motion, MotionKind::Free);
  EXPECT_TRUE(b.dofs.x && b.dofs.z && b.dofs.ry);
  EXPECT_FALSE(b.dofs.y || b.dofs.rx || b.dofs.rz);
  EXPECT_DOUBLE_EQ(b.contact.restitution, 0.2);
  EXPECT_EQ(b.center_of_mass, Vec3::Zero());
  EXPECT_FALSE(b.inertia.has_value());
  EXPECT_EQ(b.shell.layers, 3);
  ASSERT_EQ(s.moorings.size(), 1u);
  const MooringConfig& m = s.moorings[0];
  EXPECT_EQ(m.body, "box");
  EXPECT_EQ(m.anchor, Vec3(1.5, 0, 0));
  EXPECT_EQ(m.fairlead, Vec3(-0.15, 0, -0.1));
  EXPECT_EQ(m.law, MooringLaw::Bilinear);
  EXPECT_DOUBLE_EQ(m.k2, 1000);
  EXPECT_DOUBLE_EQ(m.rest_length, 0.4);
  EXPECT_FALSE(m.two_sided);
  EXPECT_EQ(s.coupling.force, WrenchMethod::Pairwise);
}

TEST(Bodies, Defaults) {
  const SceneConfig s = load_scene_from_string(
      kMinimal2d, {"bodies=[{shape: {type: circle, radius: 0.1}, position: [2, 1], mass: 12}]"});
  const BodyConfig& b = s.bodies[0];
  EXPECT_EQ(b.name, "body_0");
  EXPECT_EQ(b.motion, MotionKind::Free);
  EXPECT_TRUE(b.mass_given);
  EXPECT_NEAR(b.density, 12 / (kPi * 0.01), 1e-9);
  EXPECT_DOUBLE_EQ(b.contact.restitution, 0);
  EXPECT_DOUBLE_EQ(b.contact.friction, 0.5);
  EXPECT_TRUE(b.orientation.isApprox(Quat::Identity()));
}

TEST(Bodies, AngleIsCounterClockwiseInXzView) {
  const SceneConfig s = load_scene_from_string(
      kMinimal2d, {"bodies=[{shape: {type: box, size: [0.2, 0.1]}, position: [2, 1], density: 500, "
                   "angle_deg: 90, angular_velocity: 2}]"});
  const BodyConfig& b = s.bodies[0];
  // x (right) turns to z (up).
  EXPECT_TRUE((b.orientation * Vec3(1, 0, 0)).isApprox(Vec3(0, 0, 1), 1e-12));
  EXPECT_TRUE(b.angular_velocity.isApprox(Vec3(0, -2, 0)));
}

TEST(Bodies, WedgeCentroidAndMass) {
  const SceneConfig s = load_scene_from_string(
      kMinimal2d,
      {"bodies=[{name: w, shape: {type: wedge, breadth: 0.5, deadrise_deg: 30}, "
       "position: [2, 1.5], mass: 241, motion: free, velocity: [0, -6.15], dofs: [z]}]"});
  const BodyConfig& b = s.bodies[0];
  const double h = 0.25 * std::tan(kPi / 6);
  EXPECT_NEAR(b.center_of_mass.z(), 2.0 / 3.0 * h, 1e-12);
  EXPECT_NEAR(b.density, 241 / (0.25 * h), 1e-9);
  EXPECT_TRUE(b.dofs.z && !b.dofs.x && !b.dofs.ry);
  // c0 = 10 * max(sqrt(2 g 1), the spray root's speed (pi/2) V cot(30 deg) at
  // the entry speed V after falling 0.5 m onto the water)
  EXPECT_NEAR(s.fluid.sound_speed,
              10 * std::sqrt(6.15 * 6.15 + 2 * 9.81 * 0.5) * 0.5 * kPi / std::tan(kPi / 6), 1e-9);
}

TEST(Bodies, PrescribedMotions) {
  const SceneConfig s = load_scene_from_string(
      kMinimal2d,
      {"bodies=[{name: a, shape: {type: circle, radius: 0.1}, position: [1.5, 1], density: 1000, "
       "motion: prescribed, velocity: [0, 1]},"
       "{name: b, shape: {type: circle, radius: 0.1}, position: [2.5, 1], density: 1000, "
       "motion: prescribed, prescribed: {type: sinusoid, amplitude: [0.1, 0], period: 2, phase: "
       "0.5, ramp: 3}},"
       "{name: c, shape: {type: circle, radius: 0.1}, position: [3.5, 1], density: 1000, "
       "motion: prescribed, angular_velocity: 0.5, prescribed: {type: table, table: [[0, 0, -2], "
       "[1, 0, -1]]}}]"});
  EXPECT_EQ(s.bodies[0].prescribed.type, PrescribedKind::ConstantVelocity);
  EXPECT_EQ(s.bodies[0].velocity, Vec3(0, 0, 1));
  EXPECT_EQ(s.bodies[1].prescribed.type, PrescribedKind::Sinusoid);
  EXPECT_EQ(s.bodies[1].prescribed.amplitude, Vec3(0.1, 0, 0));
  EXPECT_DOUBLE_EQ(s.bodies[1].prescribed.period, 2);
  EXPECT_DOUBLE_EQ(s.bodies[1].prescribed.phase, 0.5);
  EXPECT_DOUBLE_EQ(s.bodies[1].prescribed.ramp, 3);
  EXPECT_DOUBLE_EQ(s.bodies[0].prescribed.ramp, 0);
  const auto& table = s.bodies[2].prescribed.table;
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0].velocity, Vec3(0, 0, -2));
  EXPECT_EQ(table[1].velocity, Vec3(0, 0, -1));
  EXPECT_EQ(s.bodies[2].angular_velocity, Vec3(0, -0.5, 0));
}

TEST(BodyErrors, PrescribedVelocityComesFromTheMotion) {
  const std::string body =
      "bodies=[{shape: {type: circle, radius: 0.1}, position: [2, 1], density: 1000, "
      "motion: prescribed, velocity: [0, 1], prescribed: ";
  EXPECT_CONTAINS(load_error(kMinimal2d, {body + "{type: table, table: [[0, 0, 1]]}}]"}).what(),
                  "--set bodies[0].velocity: comes from the prescribed table; leave it out");
  EXPECT_CONTAINS(
      load_error(kMinimal2d, {body + "{type: sinusoid, amplitude: [0, 0.1], period: 1}}]"}).what(),
      "bodies[0].velocity: comes from the sinusoid's amplitude and period");
  EXPECT_CONTAINS(load_error(kMinimal2d, {"bodies=[{shape: {type: circle, radius: 0.1}, position: "
                                          "[2, 1], density: 1000, motion: prescribed, prescribed: "
                                          "{type: sinusoid, amplitude: [0, 0.1], period: 1, "
                                          "ramp: -1}}]"})
                      .what(),
                  "bodies[0].prescribed.ramp: must be >= 0");
  EXPECT_CONTAINS(load_error(kMinimal2d, {body + "{type: table, table: [[0, 0, 1, 3]]}}]"}).what(),
                  "bodies[0].prescribed.table[0]: expected a row [t, vx, vz] (got [0, 0, 1, 3])");
  EXPECT_CONTAINS(
      load_error(kMinimal2d, {body + "{type: table, table: [[0, 0, 1], [0, 0, 2]]}}]"}).what(),
      "bodies[0].prescribed.table[1]: times must increase from row to row");
}

TEST(Bodies, ThreeDimensionalShapesAndInertia) {
  const SceneConfig s = load_scene_from_string(R"(dimension: 3
time: {end: 1}
fluid:
  dp: 0.05
  blocks: [{box: {min: [0, 0, 0], max: [2, 1, 0.5]}}]
domain:
  tank: {min: [0, 0, 0], max: [2, 1, 1.5]}
bodies:
  - {name: s, shape: {type: sphere, radius: 0.1}, position: [0.5, 0.5, 1], density: 500}
  - {name: c, shape: {type: cylinder, radius: 0.1, length: 0.4}, position: [1.0, 0.5, 1],
     mass: 5, orientation: [0, 0, 90], inertia: [1, 2, 3]}
  - {name: b, shape: {type: box, size: [0.2, 0.2, 0.1]}, position: [1.5, 0.5, 1], density: 500,
     orientation: {quaternion: [2, 0, 0, 0]}, angular_velocity: [0, 0, 1],
     inertia: [[1, 0.1, 0], [0.1, 1, 0], [0, 0, 1]]}
joints:
  - {name: hinge, body: b, pivot: [1.5, 0.5, 1.05], axis: [0, 2, 0], stiffness: 10}
)");
  EXPECT_NEAR(s.bodies[0].mass, 500 * 4.0 / 3.0 * kPi * 1e-3, 1e-12);
  EXPECT_TRUE((s.bodies[1].orientation * Vec3(1, 0, 0)).isApprox(Vec3(0, 1, 0), 1e-12));
  ASSERT_TRUE(s.bodies[1].inertia.has_value());
  EXPECT_EQ(s.bodies[1].inertia->diagonal(), Vec3(1, 2, 3));
  EXPECT_TRUE(s.bodies[2].orientation.isApprox(Quat::Identity()));
  EXPECT_DOUBLE_EQ((*s.bodies[2].inertia)(0, 1), 0.1);
  EXPECT_TRUE(s.bodies[0].dofs.y && s.bodies[0].dofs.rx);
  ASSERT_EQ(s.joints.size(), 1u);
  EXPECT_EQ(s.joints[0].other, "ground");
  EXPECT_EQ(s.joints[0].axis, Vec3(0, 1, 0));
}

TEST(Bodies, JointIn2d) {
  const SceneConfig s =
      load_scene_from_string(kWithBody, {"joints=[{name: flap, body: box, pivot: [2.0, 0.4], "
                                         "stiffness: 5, damping: 1, rest_angle_deg: 10}]"});
  EXPECT_EQ(s.joints[0].axis, Vec3(0, -1, 0));
  EXPECT_DOUBLE_EQ(s.joints[0].rest_angle_deg, 10);
}

TEST(Bodies, MooringLaws) {
  const SceneConfig s =
      load_scene_from_string(kWithBody, {"moorings=[{body: box, anchor: [2, 0], fairlead: [0, "
                                         "-0.1], law: linear, k1: 50, two_sided: true},"
                                         "{body: box, anchor: [2.2, 0], fairlead: [0, -0.1], law: "
                                         "study, k1: 50, k2: 500, d1: 0.1}]"});
  EXPECT_EQ(s.moorings[0].name, "line_0");
  EXPECT_EQ(s.moorings[0].law, MooringLaw::Linear);
  EXPECT_TRUE(s.moorings[0].two_sided);
  EXPECT_EQ(s.moorings[1].law, MooringLaw::Study);
}

TEST(BodyErrors, UnknownMooringBody) {
  const ConfigError e =
      load_error(edited(kWithBody, "{name: line1, body: box,", "{name: line1, body: boks,"));
  EXPECT_CONTAINS(
      e.what(),
      "scene.yaml:21: moorings[0].body: unknown body 'boks' (known: box); did you mean 'box'?");
}

TEST(BodyErrors, JointBodies) {
  EXPECT_CONTAINS(
      load_error(kWithBody, {"joints=[{body: box, other: lid, pivot: [2, 0.4]}]"}).what(),
      "joints[0].other: unknown body 'lid' (known: box, ground)");
  EXPECT_CONTAINS(
      load_error(kWithBody, {"joints=[{body: box, other: box, pivot: [2, 0.4]}]"}).what(),
      "joints[0].other: a joint needs two different bodies");
  EXPECT_CONTAINS(
      load_error(kWithBody, {"joints=[{body: box, pivot: [2, 0.4], axis: [0, 1]}]"}).what(),
      "joints[0].axis: a 2D hinge always turns about y; leave axis out");
}

TEST(BodyErrors, DuplicateBodyNames) {
  const std::string twice = edited(kWithBody, "moorings:", R"(  - name: box
    shape: {type: circle, radius: 0.1}
    position: [3, 1]
    mass: 1
moorings:)");
  EXPECT_CONTAINS(load_error(twice).what(),
                  "scene.yaml:20: bodies[1].name: duplicate body name 'box' (also bodies[0])");
}

TEST(BodyErrors, DensityOrMassExactlyOne) {
  EXPECT_CONTAINS(
      load_error(edited(kWithBody, "    density: 500", "    density: 500\n    mass: 3")).what(),
      "scene.yaml:16: bodies[0].mass: give 'density' or 'mass', not both");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "    density: 500\n", "")).what(),
                  "scene.yaml:11: missing required key 'density' or 'mass' in bodies[0]");
}

TEST(BodyErrors, OutsideTheDomain) {
  const ConfigError e =
      load_error(edited(kWithBody, "position: [2.0, 0.5]", "position: [3.95, 0.5]"));
  EXPECT_CONTAINS(e.what(),
                  "scene.yaml:13: bodies[0].position: body 'box' reaches outside the domain "
                  "(x from 3.8 to 4.1, tank x from 0 to 4)");
}

TEST(BodyErrors, AboveAnOpenTopIsFine) {
  EXPECT_NO_THROW(
      load_scene_from_string(edited(kWithBody, "position: [2.0, 0.5]", "position: [2.0, 3.5]"),
                             {"domain.tank.open_top=true"}));
  EXPECT_CONTAINS(
      load_error(edited(kWithBody, "position: [2.0, 0.5]", "position: [2.0, 3.5]")).what(),
      "body 'box' reaches outside the domain (z from 3.4 to 3.6, tank z from 0 to 3)");
}

TEST(BodyErrors, ShapeKeysAndTypes) {
  EXPECT_CONTAINS(
      load_error(edited(kWithBody, "{type: box, size: [0.3, 0.2]}", "{type: box, radius: 0.3}"))
          .what(),
      "scene.yaml:12: bodies[0].shape.radius: key 'radius' does not apply to a box shape (it "
      "takes: type, size)");
  EXPECT_CONTAINS(
      load_error(edited(kWithBody, "{type: box, size: [0.3, 0.2]}", "{type: sphere, radius: 0.3}"))
          .what(),
      "scene.yaml:12: bodies[0].shape.type: shape 'sphere' is 3D only");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "{type: box, size: [0.3, 0.2]}",
                                    "{type: box, size: [0.3, 0.2, 0.1]}"))
                      .what(),
                  "bodies[0].shape.size: expected [x, z] (2 numbers in 2D), got 3 entries");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "{type: box, size: [0.3, 0.2]}",
                                    "{type: wedge, breadth: 0.5, deadrise_deg: 95}"))
                      .what(),
                  "bodies[0].shape.deadrise_deg: must be between 0 and 90 degrees (got 95)");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "{type: box, size: [0.3, 0.2]}",
                                    "{type: polygon, points: [[0, 0], [0, 0.1], [0.1, 0]]}"))
                      .what(),
                  "bodies[0].shape.points: polygon points must go counter-clockwise");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "{type: box, size: [0.3, 0.2]}",
                                    "{type: boxx, size: [0.3, 0.2]}"))
                      .what(),
                  "bodies[0].shape.type: unknown value 'boxx' (allowed: box, circle, wedge, "
                  "polygon, sphere, cylinder); did you mean 'box'?");
}

TEST(BodyErrors, MotionAndDofs) {
  EXPECT_CONTAINS(
      load_error(edited(kWithBody, "motion: free\n    velocity: [0.0, 0.0]",
                        "motion: fixed\n    velocity: [0.0, 1.0]"))
          .what(),
      "scene.yaml:17: bodies[0].velocity: a fixed body does not move; use motion: prescribed");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "dofs: [x, z, ry]", "dofs: [x, y]")).what(),
                  "scene.yaml:18: bodies[0].dofs[1]: unknown value 'y' (allowed: x, z, ry)");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "angle_deg: 0", "orientation: [0, 0, 0]")).what(),
                  "bodies[0].orientation: is for 3D bodies; use angle_deg in 2D");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "motion: free", "motion: floating")).what(),
                  "bodies[0].motion: unknown value 'floating' (allowed: fixed, prescribed, free)");
}

TEST(BodyErrors, MooringLawKeys) {
  EXPECT_CONTAINS(load_error(edited(kWithBody, "law: bilinear", "law: linear")).what(),
                  "moorings[0].k2: key 'k2' does not apply to a linear mooring");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "k2: 1000, d1: 0.05, ", "")).what(),
                  "scene.yaml:21: missing required key 'k2' in moorings[0]");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "k1: 100", "k1: -100")).what(),
                  "scene.yaml:22: moorings[0].k1: must be >= 0 (got -100)");
}

// kWithBody with line1 a lumped line: lines 21 (name ... fairlead), 22 (its keys).
std::string lumped_scene(const std::string& keys) {
  return edited(kWithBody, "law: bilinear, k1: 100, k2: 1000, d1: 0.05, rest_length: 0.4}",
                "law: lumped, " + keys + "}");
}
const std::string kLumpedKeys = "length: 1.0, diameter: 0.01, mass_per_length: 1, ea: 500";

TEST(Bodies, LumpedMooringLoads) {
  const SceneConfig s = load_scene_from_string(
      lumped_scene(kLumpedKeys + ", segments: 12, damping_ratio: 0.5, start: straight, "
                                 "seabed: {level: -0.1, friction: 0.3}"));
  const MooringConfig& m = s.moorings[0];
  EXPECT_EQ(m.law, MooringLaw::Lumped);
  EXPECT_EQ(m.segments, 12);
  EXPECT_EQ(m.length, 1.0);
  EXPECT_EQ(m.diameter, 0.01);
  EXPECT_EQ(m.mass_per_length, 1.0);
  EXPECT_EQ(m.ea, 500);
  EXPECT_EQ(m.damping_ratio, 0.5);
  EXPECT_EQ(m.axial_damping, 0.0);
  EXPECT_EQ(m.cd_normal, 1.2);  // defaults
  EXPECT_EQ(m.cd_axial, 0.008);
  EXPECT_EQ(m.ca_normal, 1.0);
  EXPECT_EQ(m.ca_axial, 0.0);
  EXPECT_EQ(m.start, LineStart::Straight);
  EXPECT_TRUE(m.seabed_given);
  EXPECT_EQ(m.seabed.level, -0.1);
  EXPECT_EQ(m.seabed.friction, 0.3);
  EXPECT_EQ(m.seabed.stiffness, 3e6);
  EXPECT_EQ(m.seabed.damping, 3e5);
  EXPECT_EQ(m.seabed.friction_velocity, 0.01);
  EXPECT_FALSE(load_scene_from_string(lumped_scene(kLumpedKeys)).moorings[0].seabed_given);
}

TEST(BodyErrors, LumpedMooringKeys) {
  EXPECT_CONTAINS(load_error(lumped_scene(kLumpedKeys + ", k1: 100")).what(),
                  "moorings[0].k1: key 'k1' does not apply to a lumped mooring (it takes: name, "
                  "body, anchor, fairlead, law, segments, length, diameter, mass_per_length, ea, "
                  "axial_damping, damping_ratio, cd_normal, cd_axial, ca_normal, ca_axial, "
                  "start, seabed)");
  EXPECT_CONTAINS(load_error(edited(kWithBody, "rest_length: 0.4", "seabed: {level: 0}")).what(),
                  "moorings[0].seabed: key 'seabed' does not apply to a bilinear mooring");
  EXPECT_CONTAINS(
      load_error(lumped_scene("length: 1.0, diameter: 0.01, mass_per_length: 1")).what(),
      "scene.yaml:21: missing required key 'ea' in moorings[0]");
  EXPECT_CONTAINS(
      load_error(lumped_scene("length: 1.0, diameter: 0.01, mass_per_length: 1, ea: -5")).what(),
      "scene.yaml:22: moorings[0].ea: must be > 0 (got -5)");
  EXPECT_CONTAINS(load_error(lumped_scene(kLumpedKeys + ", segments: 0")).what(),
                  "scene.yaml:22: moorings[0].segments: must be >= 1 (got 0)");
  EXPECT_CONTAINS(load_error(lumped_scene(kLumpedKeys + ", cd_normal: -1")).what(),
                  "scene.yaml:22: moorings[0].cd_normal: must be >= 0 (got -1)");
  EXPECT_CONTAINS(load_error(lumped_scene(kLumpedKeys + ", start: curved")).what(),
                  "scene.yaml:22: moorings[0].start: unknown value 'curved' (allowed: catenary, "
                  "straight)");
  EXPECT_CONTAINS(load_error(lumped_scene(kLumpedKeys + ", seabed: {friction: 0.3}")).what(),
                  "scene.yaml:22: missing required key 'level' in moorings[0].seabed");
  EXPECT_CONTAINS(
      load_error(lumped_scene(kLumpedKeys + ", seabed: {level: 0, frictoin: 0.3}")).what(),
      "unknown key 'frictoin'");
  EXPECT_CONTAINS(
      load_error(lumped_scene(kLumpedKeys + ", seabed: {level: 0, friction_velocity: 0}")).what(),
      "scene.yaml:22: moorings[0].seabed.friction_velocity: must be > 0 (got 0)");
}

TEST(BodyErrors, CouplingRanges) {
  EXPECT_CONTAINS(load_error(edited(kWithBody, "interval_steps: 1", "interval_steps: 0")).what(),
                  "scene.yaml:23: coupling.interval_steps: must be >= 1 (got 0)");
  EXPECT_CONTAINS(
      load_error(edited(kWithBody, "force: pairwise", "force: pressure")).what(),
      "coupling.force: unknown value 'pressure' (allowed: pairwise, pressure_integration)");
}

}  // namespace
}  // namespace floatsph::test
