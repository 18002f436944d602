// A 2D free body whose `inertia:` is a number (I_yy per metre, as the README
// documents) is accepted by both body engines and turns with that inertia:
// a moment M about y held for dt gives the angular velocity M dt / I_yy.
#include <string>

#include "configs/scene_writer.h"
#include "tests/coupling/coupling_test_util.h"
#include "tests/json_reader.h"

namespace floatsph {
namespace {

// A box whose own inertia would be 500 * 0.2 * 0.1 * (0.2^2 + 0.1^2) / 12 =
// 0.0417 kg m; `inertia:` gives 0.7 instead.
std::string scene(const std::string& engine) {
  return std::string(R"(
dimension: 2
time: {end: 0.1}
fluid:
  dp: 0.02
  blocks:
    - box: {min: [0.0, 0.0], max: [0.6, 0.2]}
domain:
  tank: {min: [0.0, 0.0], max: [0.6, 0.6], open_top: true}
output: {particles: false}
coupling: {engine: )") +
         engine + R"(}
bodies:
  - {name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.4], density: 500,
     inertia: 0.7}
)";
}

void expect_turns_with_the_given_inertia(const std::string& engine) {
  SCOPED_TRACE(engine);
  std::unique_ptr<test::CoupledRun<2>> run;
  ASSERT_NO_THROW(run = std::make_unique<test::CoupledRun<2>>(scene(engine)));
  ASSERT_NE(run->bodies, nullptr);
  // The resolved scene (summary.json's "scene") holds the number given.
  const test::Json j = test::parse_json(scene_to_json(run->scene));
  EXPECT_EQ(j.at("bodies").at(0).at("inertia").get<double>(), 0.7);

  BodyEngine& e = run->bodies->engine();
  const Real moment = 0.35, dt = 0.01;  // N m per metre, s
  e.set_fluid_wrench(0, Vec3::Zero(), Vec3(0, moment, 0));
  e.advance(dt);
  const BodyState s = e.state(0);
  std::printf("[ measured ] %s: omega_y = %.15g rad/s (M dt / I_yy = %.15g)\n", engine.c_str(),
              s.angular_velocity.y(), moment * dt / 0.7);
  EXPECT_NEAR(s.angular_velocity.y(), moment * dt / 0.7, 1e-9 * moment * dt / 0.7);
  EXPECT_EQ(s.angular_velocity.x(), 0.0);
  EXPECT_EQ(s.angular_velocity.z(), 0.0);
}

TEST(ScalarInertia2d, BulletTurnsWithTheGivenInertia) {
  expect_turns_with_the_given_inertia("bullet");
}

TEST(ScalarInertia2d, AnalyticTurnsWithTheGivenInertia) {
  expect_turns_with_the_given_inertia("analytic");
}

}  // namespace
}  // namespace floatsph
