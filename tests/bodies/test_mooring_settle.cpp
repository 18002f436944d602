// A body hanging in air on a damped bilinear line settles at the analytic
// stretch in each stiffness range, in both engines.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/angle_2d.h"
#include "engine_test_util.h"

namespace floatsph {
namespace {

using test::EngineKind;

struct Case {
  Real mass;
  Real expected_stretch;
};

constexpr Real kG = 9.81, kK1 = 1e4, kK2 = 4e5, kD1 = 2e-3;

void hang(EngineKind kind, const Shape& shape, const Case& c) {
  SCOPED_TRACE(std::string(test::engine_name(kind)) + (shape.is_2d() ? " 2D" : " 3D") + " mass " +
               std::to_string(c.mass));
  auto engine = test::make_engine(kind);
  engine->set_gravity(Vec3(0, 0, -kG));
  BodyDescription body = make_body_with_mass("weight", shape, c.mass);
  const int id = engine->add_body(body);
  MooringLine line;
  line.body = id;
  line.fairlead = Vec3(0, 0, 0.1);  // top of the body, above the centre of mass
  line.anchor = Vec3(0, 0, 2.1);    // line just taut at the start
  line.rest_length = 2.0;
  line.law = MooringLaw::Bilinear;
  line.k1 = kK1;
  line.k2 = kK2;
  line.d1 = kD1;
  // Critical damping for the range the body ends in.
  const Real k_end = c.expected_stretch <= kD1 ? kK1 : kK2;
  line.damping = 2.0 * std::sqrt(k_end * c.mass);
  engine->add_mooring(line);
  for (int i = 0; i < 500; ++i) engine->advance(1e-3);
  const MooringState m = engine->mooring_state(0);
  EXPECT_NEAR(m.stretch / c.expected_stretch, 1.0, 1e-8);
  EXPECT_NEAR(m.tension / (c.mass * kG), 1.0, 1e-8);
  EXPECT_NEAR(m.force.z() / (c.mass * kG), 1.0, 1e-8);
  EXPECT_NEAR(engine->state(id).position.z(), -c.expected_stretch, 1e-8 * c.expected_stretch);
}

TEST(MooringSettle, BilinearBothRangesBothEngines) {
  const Case soft{1.0, 1.0 * kG / kK1};                         // d <= d1
  const Case stiff{50.0, kD1 + (50.0 * kG - kK1 * kD1) / kK2};  // d > d1
  ASSERT_LT(soft.expected_stretch, kD1);
  ASSERT_GT(stiff.expected_stretch, kD1);
  for (EngineKind k : {EngineKind::Analytic, EngineKind::Bullet}) {
    for (const Shape& s : {Shape::box_2d(0.2, 0.2), Shape::sphere(0.1)}) {
      hang(k, s, soft);
      hang(k, s, stiff);
    }
  }
}

TEST(MooringSettle, SlackLineCarriesNothing) {
  for (EngineKind k : {EngineKind::Analytic, EngineKind::Bullet}) {
    auto engine = test::make_engine(k);
    const int id = engine->add_body(make_body("b", Shape::box_2d(0.2, 0.2), 500));
    MooringLine line;
    line.body = id;
    line.anchor = Vec3(0, 0, -1);
    line.rest_length = 1.5;  // slack by 0.5 m
    line.k1 = 1e4;
    line.law = MooringLaw::Linear;
    engine->add_mooring(line);
    engine->set_fluid_wrench(id, Vec3(0, 0, -10.0), Vec3::Zero());
    engine->advance(0.01);
    const MooringState m = engine->mooring_state(0);
    EXPECT_LT(m.stretch, -0.4);
    EXPECT_EQ(m.tension, 0.0);
    const Real mass = 0.04 * 500;
    EXPECT_NEAR(engine->state(id).linear_velocity.z(), -10.0 / mass * 0.01, 1e-12);
  }
}

TEST(MooringSettle, LinePullsAtTheFairleadInShapeCoordinates) {
  // A wedge turned a quarter turn counter-clockwise, with the line at its
  // keel (shape origin), away from the centre of mass (0, 0, 2h/3).
  const Shape wedge = Shape::wedge_2d(0.4, 30);
  const Real h = 0.2 * std::tan(30 * std::numbers::pi / 180);
  const Real arm = 2 * h / 3;  // keel - centre of mass, turned to +x
  for (EngineKind k : {EngineKind::Analytic, EngineKind::Bullet}) {
    SCOPED_TRACE(test::engine_name(k));
    auto engine = test::make_engine(k);
    BodyDescription body = make_body("wedge", wedge, 800);
    body.position = Vec3(1, 0, 2);
    body.orientation = quaternion_from_angle_2d(0.5 * std::numbers::pi);
    const int id = engine->add_body(body);
    MooringLine line;
    line.body = id;
    line.fairlead = Vec3::Zero();
    line.anchor = Vec3(1 + arm, 0, 1);  // 1 m straight below the keel
    line.rest_length = 0.5;
    line.law = MooringLaw::Linear;
    line.k1 = 100;
    engine->add_mooring(line);
    const MooringState m0 = engine->mooring_state(0);
    EXPECT_NEAR(m0.stretch, 0.5, 1e-14);
    EXPECT_NEAR((m0.force - Vec3(0, 0, -50)).norm(), 0, 1e-12);
    const Real dt = 1e-4;
    engine->advance(dt);
    const BodyState s = engine->state(id);
    // torque (arm, 0, 0) x (0, 0, -50) = (0, 50 arm, 0)
    EXPECT_NEAR(s.angular_velocity.y(), 50 * arm * dt / body.inertia(1, 1), 1e-15);
    EXPECT_NEAR(s.linear_velocity.z(), -50 * dt / body.mass, 1e-15);
  }
}

}  // namespace
}  // namespace floatsph
