// set_added_inertia: a free body accelerates as if its mass and moments
// were larger, while gravity still pulls on its own mass; both engines agree.
#include <gtest/gtest.h>

#include "engine_test_util.h"

namespace floatsph {
namespace {

using test::EngineKind;

class AddedInertia : public ::testing::TestWithParam<EngineKind> {};

TEST_P(AddedInertia, LinearAccelerationUsesOwnWeightOverAugmentedMass) {
  auto engine = test::make_engine(GetParam());
  engine->set_gravity(Vec3(0, 0, -9.81));
  BodyDescription body = make_body("light", Shape::box_3d(Vec3(0.2, 0.2, 0.2)), 100.0);
  const int id = engine->add_body(body);
  const Real m = body.mass, M = 19 * m;  // added mass 19 times the body's
  const Vec3 f(2.0, -1.0, 80.0);
  engine->set_fluid_wrench(id, f, Vec3::Zero());
  engine->set_added_inertia(id, M, Vec3::Zero());
  engine->advance(0.01);
  const Vec3 expected = (f + m * Vec3(0, 0, -9.81)) / (m + M);
  EXPECT_NEAR((engine->state(id).linear_acceleration - expected).norm(), 0, 1e-9);
  // Back to the body's own mass.
  engine->set_added_inertia(id, 0, Vec3::Zero());
  engine->advance(0.01);
  EXPECT_NEAR((engine->state(id).linear_acceleration - (f / m + Vec3(0, 0, -9.81))).norm(), 0,
              1e-9);
}

TEST_P(AddedInertia, AngularAccelerationUsesAugmentedMoments) {
  auto engine = test::make_engine(GetParam());
  engine->set_gravity(Vec3::Zero());
  BodyDescription body = make_body("plate", Shape::box_3d(Vec3(0.4, 0.2, 0.1)), 500.0);
  const int id = engine->add_body(body);
  // Box axes are principal; about z the moment is m (a^2 + b^2) / 12.
  const Real Iz = body.mass * (0.4 * 0.4 + 0.2 * 0.2) / 12;
  const Real added = 3 * Iz;
  engine->set_fluid_wrench(id, Vec3::Zero(), Vec3(0, 0, 0.5));
  engine->set_added_inertia(id, 0, Vec3(0, 0, added));
  engine->advance(1e-3);  // short: the body barely turns, the gyroscopic term is zero about z
  EXPECT_NEAR(engine->state(id).angular_acceleration.z(), 0.5 / (Iz + added), 1e-9);
}

TEST_P(AddedInertia, PrescribedBodiesIgnoreIt) {
  auto engine = test::make_engine(GetParam());
  engine->set_gravity(Vec3(0, 0, -9.81));
  BodyDescription body = make_body("driven", Shape::box_3d(Vec3(0.2, 0.2, 0.2)), 100.0);
  body.motion = MotionKind::Prescribed;
  body.prescribed = PrescribedMotion::constant_velocity(Vec3(0, 0, 1), Vec3::Zero());
  const int id = engine->add_body(body);
  engine->set_added_inertia(id, 50.0, Vec3::Ones());
  engine->advance(0.1);
  EXPECT_NEAR(engine->state(id).position.z(), 0.1, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Engines, AddedInertia,
                         ::testing::Values(EngineKind::Analytic, EngineKind::Bullet),
                         [](const auto& info) { return test::engine_name(info.param); });

}  // namespace
}  // namespace floatsph
