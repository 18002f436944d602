// Hinges in BulletEngine: a flap on a rotational spring, a two-link chain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bodies/analytic_engine.h"
#include "bodies/angle_2d.h"
#include "bodies/bullet_engine.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

TEST(Hinge, SpringFlapOscillatesAtTheAnalyticPeriod) {
  // 2D flap 0.1 m thick, 1 m tall, hinged at its top edge; no gravity.
  const Real thick = 0.1, tall = 1.0, rho = 500;
  BodyDescription flap = make_body("flap", Shape::box_2d(thick, tall), rho);
  const Real m = flap.mass;
  const Real i_pivot = m * (thick * thick + tall * tall) / 12 + m * 0.25 * tall * tall;
  const Real period = 0.5;
  const Real k = i_pivot * std::pow(2 * kPi / period, 2);
  BulletEngine engine;
  const int id = engine.add_body(flap);
  HingeDescription hinge;
  hinge.body_a = id;
  hinge.pivot = Vec3(0, 0, 0.5 * tall);
  hinge.axis = Vec3(0, 1, 0);
  hinge.stiffness = k;
  hinge.rest_angle = 0.1;  // starts 0.1 rad off its rest angle
  engine.add_hinge(hinge);
  std::vector<Real> crossings;
  Real prev = -0.1;
  Real t = 0;
  const Real dt = 1e-4;
  while (t < 2.2 * period) {
    engine.advance(dt);
    t += dt;
    const Real off = engine.hinge_angle(0) - 0.1;
    if ((off > 0) != (prev > 0)) crossings.push_back(t - dt * off / (off - prev));
    prev = off;
    // The flap turns about the pivot: its centre stays tall/2 from it.
    const BodyState s = engine.state(id);
    ASSERT_NEAR((s.position - hinge.pivot).norm(), 0.5 * tall, 1e-4);
    // Positive hinge angle about +y is clockwise in the x-z view.
    ASSERT_NEAR(engine.hinge_angle(0), -angle_2d_from_quaternion(s.orientation), 1e-9);
  }
  ASSERT_GE(crossings.size(), 4u);
  const Real measured = 2 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 0.01);
  // Undamped: the amplitude is kept (max angle near 0.2).
}

TEST(Hinge, TwoLinkChainHoldsTogether) {
  BulletEngine engine;
  engine.set_gravity(Vec3(0, 0, -9.81));
  BodyDescription upper = make_body("upper", Shape::box_2d(0.5, 0.05), 300);
  upper.position = Vec3(0.25, 0, 0);
  BodyDescription lower = make_body("lower", Shape::box_2d(0.5, 0.05), 300);
  lower.position = Vec3(0.75, 0, 0);
  const int u = engine.add_body(upper), l = engine.add_body(lower);
  HingeDescription top;
  top.body_a = u;
  top.pivot = Vec3(0, 0, 0);
  engine.add_hinge(top);
  HingeDescription mid;
  mid.body_a = l;
  mid.body_b = u;
  mid.pivot = Vec3(0.5, 0, 0);
  mid.damping = 0.5;
  engine.add_hinge(mid);
  for (int i = 0; i < 500; ++i) {
    engine.advance(1e-3);
    const BodyState su = engine.state(u), sl = engine.state(l);
    const Vec3 end_u = su.position + su.orientation * Vec3(0.25, 0, 0);
    const Vec3 start_l = sl.position + sl.orientation * Vec3(-0.25, 0, 0);
    ASSERT_LT((end_u - start_l).norm(), 1e-3);
    ASSERT_LT((su.position - su.orientation * Vec3(0.25, 0, 0)).norm(), 1e-3);
  }
  // It swung down.
  EXPECT_LT(engine.state(l).position.z(), -0.3);
  EXPECT_EQ(engine.state(l).position.y(), 0.0);
}

TEST(Hinge, AnalyticEngineRefusesHinges) {
  AnalyticEngine engine;
  engine.add_body(make_body("b", Shape::box_2d(1, 1), 1));
  EXPECT_THROW(engine.add_hinge(HingeDescription{}), std::logic_error);
}

}  // namespace
}  // namespace floatsph
