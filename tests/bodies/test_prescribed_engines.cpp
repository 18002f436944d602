// Prescribed and fixed bodies in both engines; a prescribed body pushes a free one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/angle_2d.h"
#include "bodies/prescribed_state.h"
#include "engine_test_util.h"

namespace floatsph {
namespace {

using test::EngineKind;

TEST(PrescribedEngines, FollowTheMotionExactly) {
  const Real period = 0.37;
  BodyDescription body = make_body("paddle", Shape::wedge_2d(0.4, 25), 1000);
  body.motion = MotionKind::Prescribed;
  body.position = Vec3(0.2, 0, 1.0);
  body.orientation = quaternion_from_angle_2d(0.1);
  body.prescribed = PrescribedMotion::sinusoid(Vec3(0.05, 0, 0.02), period, 0.3, Vec3(0, -0.8, 0));
  BodyDescription fixed = make_body("rock", Shape::box_2d(1, 1), 2000);
  fixed.motion = MotionKind::Fixed;
  fixed.position = Vec3(3, 0, 0);
  for (EngineKind k : {EngineKind::Analytic, EngineKind::Bullet}) {
    SCOPED_TRACE(test::engine_name(k));
    auto engine = test::make_engine(k);
    engine->set_gravity(Vec3(0, 0, -9.81));
    const int id = engine->add_body(body);
    const int rock = engine->add_body(fixed);
    Real t = 0;
    for (Real dt : {1e-4, 3.3e-4, 1e-3, 2.5e-3, 1e-2}) {
      engine->advance(dt);
      t += dt;
      const BodyState s = engine->state(id);
      const Real w = 2 * std::numbers::pi / period;
      const Vec3 a(0.05, 0, 0.02);
      EXPECT_NEAR((s.position - (body.position + a * std::sin(w * t + 0.3))).norm(), 0, 1e-12);
      EXPECT_NEAR((s.linear_velocity - a * w * std::cos(w * t + 0.3)).norm(), 0, 1e-12);
      EXPECT_NEAR((s.linear_acceleration + a * w * w * std::sin(w * t + 0.3)).norm(), 0, 1e-10);
      EXPECT_NEAR(angle_2d_from_quaternion(s.orientation), 0.1 + 0.8 * t, 1e-12);
      EXPECT_EQ(s.angular_velocity, Vec3(0, -0.8, 0));
      const BodyState r = engine->state(rock);
      EXPECT_EQ(r.position, fixed.position);
      EXPECT_EQ(r.linear_velocity, Vec3::Zero());
    }
  }
}

TEST(PrescribedEngines, BulletKinematicBodyPushesAFreeBody) {
  BulletEngine engine;
  BodyDescription pusher = make_body("pusher", Shape::box_2d(0.2, 0.2), 1000);
  pusher.motion = MotionKind::Prescribed;
  pusher.prescribed = PrescribedMotion::constant_velocity(Vec3(0.5, 0, 0));
  pusher.contact.friction = 0;
  BodyDescription box = make_body("box", Shape::box_2d(0.2, 0.2), 500);
  box.position = Vec3(0.3, 0, 0);  // gap 0.1 m
  box.contact.friction = 0;
  const int p = engine.add_body(pusher);
  const int b = engine.add_body(box);
  for (int i = 0; i < 200; ++i) engine.advance(1e-3);  // 0.1 m pushed past contact
  const Real gap = engine.state(b).position.x() - engine.state(p).position.x() - 0.2;
  EXPECT_GT(gap, -1e-4);  // not overrun
  EXPECT_LT(gap, 1e-4);   // and touching: the kinematic shape is where the pose says
  EXPECT_GE(engine.state(b).linear_velocity.x(), 0.5 - 1e-6);  // carried along (or knocked ahead)
  EXPECT_NEAR(engine.state(p).position.x(), 0.1, 1e-12);
}

}  // namespace
}  // namespace floatsph
