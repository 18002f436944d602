// AnalyticEngine and BulletEngine step free bodies the same way.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/angle_2d.h"
#include "engine_test_util.h"

namespace floatsph {
namespace {

using test::EngineKind;

struct RunResult {
  BodyState state;
  MooringState mooring;
};

RunResult run_free_body(EngineKind kind, const BodyDescription& body, const Vec3& force,
                        const Vec3& moment, const MooringLine* line, int steps, Real dt) {
  auto engine = test::make_engine(kind);
  engine->set_gravity(Vec3(0, 0, -9.81));
  const int id = engine->add_body(body);
  if (line) engine->add_mooring(*line);
  engine->set_fluid_wrench(id, force, moment);
  for (int i = 0; i < steps; ++i) engine->advance(dt);
  EXPECT_NEAR(engine->time(), steps * dt, 1e-12);
  RunResult r{engine->state(id), {}};
  if (line) r.mooring = engine->mooring_state(0);
  return r;
}

void expect_agree(const BodyState& a, const BodyState& b, Real tol) {
  EXPECT_NEAR((a.position - b.position).norm(), 0, tol);
  EXPECT_NEAR(a.orientation.angularDistance(b.orientation), 0, tol);
  EXPECT_NEAR((a.linear_velocity - b.linear_velocity).norm(), 0, tol);
  EXPECT_NEAR((a.angular_velocity - b.angular_velocity).norm(), 0, tol);
  EXPECT_NEAR((a.linear_acceleration - b.linear_acceleration).norm(), 0, 1e3 * tol);
  EXPECT_NEAR((a.angular_acceleration - b.angular_acceleration).norm(), 0, 1e3 * tol);
}

TEST(EnginesAgree, Free3dBoxTumbling) {
  BodyDescription body = make_body("brick", Shape::box_3d(Vec3(0.4, 0.2, 0.1)), 800.0);
  body.position = Vec3(0.1, -0.2, 0.3);
  body.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  body.initial_linear_velocity = Vec3(0.5, 0.0, 1.0);
  body.initial_angular_velocity = Vec3(1.0, 4.0, -2.0);  // tumbles: gyroscopic terms matter
  const Vec3 f(1, -2, 3), m(0.1, 0.2, -0.05);
  const int n = 1000;
  const Real dt = 1e-4;
  const RunResult a = run_free_body(EngineKind::Analytic, body, f, m, nullptr, n, dt);
  const RunResult b = run_free_body(EngineKind::Bullet, body, f, m, nullptr, n, dt);
  expect_agree(a.state, b.state, 1e-10);
  // Linear motion against the closed form of semi-implicit Euler.
  const Real t = n * dt;
  const Vec3 acc = f / body.mass + Vec3(0, 0, -9.81);
  EXPECT_NEAR((a.state.linear_velocity - (body.initial_linear_velocity + acc * t)).norm(), 0,
              1e-12);
  const Vec3 x =
      body.position + body.initial_linear_velocity * t + 0.5 * acc * t * t * (1 + 1.0 / n);
  EXPECT_NEAR((a.state.position - x).norm(), 0, 1e-12);
  EXPECT_NEAR((b.state.linear_acceleration - acc).norm(), 0, 1e-9);
  // It did turn a lot.
  EXPECT_GT(a.state.orientation.angularDistance(body.orientation), 0.3);
}

TEST(EnginesAgree, Free3dCylinderWithTiltedAxisAndOffsetCentreOfMass) {
  // Non-diagonal inertia in shape axes: the engines turn it into principal axes.
  const Shape shape = Shape::cylinder(0.1, 0.5, Vec3(1, 1, 0));
  BodyDescription body = make_body("log", shape, 600.0);
  body.center_of_mass = Vec3(0.02, 0.0, -0.01);
  body.inertia = uniform_inertia_about(shape, body.mass, body.center_of_mass);
  body.initial_angular_velocity = Vec3(-2.0, 1.0, 3.0);
  const RunResult a = run_free_body(EngineKind::Analytic, body, Vec3(0, 0, 50), Vec3(0.3, 0, 0.1),
                                    nullptr, 1000, 1e-4);
  const RunResult b = run_free_body(EngineKind::Bullet, body, Vec3(0, 0, 50), Vec3(0.3, 0, 0.1),
                                    nullptr, 1000, 1e-4);
  expect_agree(a.state, b.state, 1e-10);
}

TEST(EnginesAgree, Free2dStaysInPlane) {
  // L-shaped section: centroid off the origin and a product of inertia.
  const Shape shape =
      Shape::polygon_2d({{0, 0}, {0.4, 0}, {0.4, 0.1}, {0.1, 0.1}, {0.1, 0.3}, {0, 0.3}});
  BodyDescription body = make_body("ell", shape, 500.0);
  body.position = Vec3(1.0, 0.0, 0.5);
  body.orientation = quaternion_from_angle_2d(0.3);
  body.initial_linear_velocity = Vec3(0.2, 5.0, -0.1);   // y part is dropped
  body.initial_angular_velocity = Vec3(1.0, -0.5, 2.0);  // only y is kept
  const Vec3 f(3, 5, -2), m(0.4, -1.2, 0.7);
  const int n = 1000;
  const Real dt = 1e-4;
  for (EngineKind k : {EngineKind::Analytic, EngineKind::Bullet}) {
    const BodyState s = run_free_body(k, body, f, m, nullptr, n, dt).state;
    SCOPED_TRACE(test::engine_name(k));
    EXPECT_EQ(s.position.y(), 0.0);
    EXPECT_EQ(s.orientation.x(), 0.0);
    EXPECT_EQ(s.orientation.z(), 0.0);
    EXPECT_EQ(s.linear_velocity.y(), 0.0);
    EXPECT_EQ(s.angular_velocity.x(), 0.0);
    EXPECT_EQ(s.angular_velocity.z(), 0.0);
    // In-plane rotation: omega_y = omega_y0 + M_y t / I_yy exactly.
    const Real iyy = shape.inertia_about_centroid(500.0)(1, 1);
    EXPECT_NEAR(s.angular_velocity.y(), -0.5 + m.y() * n * dt / iyy, 1e-12);
    const Real turned = -(-0.5 * n * dt + 0.5 * m.y() / iyy * (n * dt) * (n * dt) * (1 + 1.0 / n));
    EXPECT_NEAR(angle_2d_from_quaternion(s.orientation), 0.3 + turned, 1e-12);
    EXPECT_NEAR(s.linear_velocity.x(), 0.2 + f.x() / body.mass * n * dt, 1e-12);
  }
  const RunResult a = run_free_body(EngineKind::Analytic, body, f, m, nullptr, n, dt);
  const RunResult b = run_free_body(EngineKind::Bullet, body, f, m, nullptr, n, dt);
  expect_agree(a.state, b.state, 1e-10);
}

TEST(EnginesAgree, MooredBodySwinging) {
  // A 2D wedge on an inclined two-sided line from a fairlead off the centre
  // of mass: force and moment come from the line at every sub-step.
  const Shape shape = Shape::wedge_2d(0.5, 20.0);
  BodyDescription body = make_body("wedge", shape, 400.0);
  body.position = Vec3(0.0, 0.0, 0.0);
  MooringLine line;
  line.anchor = Vec3(-1.0, 0.0, -1.5);
  line.fairlead =
      Vec3(0.25, 0.0, 0.25 * std::tan(20.0 * std::numbers::pi / 180.0));  // right deck corner
  line.law = MooringLaw::Bilinear;
  line.k1 = 2000;
  line.k2 = 8000;
  line.d1 = 0.01;
  line.rest_length = 1.95;
  line.damping = 30;
  line.two_sided = true;
  for (Real f_up : {0.0, 800.0}) {
    const RunResult a = run_free_body(EngineKind::Analytic, body, Vec3(0, 0, f_up), Vec3::Zero(),
                                      &line, 2000, 1e-4);
    const RunResult b =
        run_free_body(EngineKind::Bullet, body, Vec3(0, 0, f_up), Vec3::Zero(), &line, 2000, 1e-4);
    expect_agree(a.state, b.state, 1e-10);
    EXPECT_NEAR(a.mooring.tension, b.mooring.tension, 1e-7);
    EXPECT_NEAR(a.mooring.stretch, b.mooring.stretch, 1e-10);
    EXPECT_GT(std::abs(a.state.angular_velocity.y()), 0.01);  // the line turned it
  }
}

}  // namespace
}  // namespace floatsph
