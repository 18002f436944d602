// Contacts in BulletEngine at SPH-size steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodies/angle_2d.h"
#include "bodies/bullet_engine.h"

namespace floatsph {
namespace {

constexpr Real kG = 9.81;

// Floor with its top at z = 0, wide and deep enough for 2D and 3D bodies.
void add_floor(BulletEngine& e, Real restitution = 0.0) {
  e.add_static_box(Vec3(-5, -5, -1), Vec3(5, 5, 0), ContactParams{restitution, 0.5});
}

void drop_and_rest(const Shape& shape, Real half_height) {
  BulletEngine engine;
  engine.set_gravity(Vec3(0, 0, -kG));
  add_floor(engine);
  BodyDescription body = make_body("box", shape, 500);
  body.position = Vec3(0, 0, half_height + 0.05);
  const int id = engine.add_body(body);
  Real deepest = 0, fastest = 0, spin = 0, tilt = 0;
  for (int i = 0; i < 800; ++i) {
    engine.advance(1e-3);
    const BodyState s = engine.state(id);
    deepest = std::min(deepest, s.position.z() - half_height);
    tilt = std::max(tilt, s.orientation.angularDistance(Eigen::Quaterniond::Identity()));
    if (i >= 300) {  // at rest since about 0.1 s
      fastest = std::max(fastest, s.linear_velocity.norm());
      spin = std::max(spin, s.angular_velocity.norm());
    }
  }
  EXPECT_GT(deepest, -1e-4);  // never sank more than 0.1 mm
  EXPECT_NEAR(engine.state(id).position.z(), half_height, 1e-4);
  EXPECT_LT(tilt, 1e-5);  // no flip, not even a rock
  // Resting contact in Bullet is not perfectly still: a contact point a
  // hair above the floor is skipped for one sub-step, which kicks the body
  // by about g dt. Bound that jitter.
  EXPECT_LT(fastest, 2e-3);
  EXPECT_LT(spin, 1e-2);
}

TEST(Contacts, Box3dComesToRestOnTheFloor) {
  drop_and_rest(Shape::box_3d(Vec3(0.3, 0.2, 0.1)), 0.05);
}

TEST(Contacts, Box2dComesToRestOnTheFloor) {
  drop_and_rest(Shape::box_2d(0.3, 0.1), 0.05);
}

TEST(Contacts, UpsideDownWedgeRestsOnItsDeck) {
  // Checks the hull placement: centre of mass off the shape origin.
  BulletEngine engine;
  engine.set_gravity(Vec3(0, 0, -kG));
  add_floor(engine);
  const Shape wedge = Shape::wedge_2d(0.4, 30);
  BodyDescription body = make_body("wedge", wedge, 500);
  body.orientation = quaternion_from_angle_2d(std::numbers::pi);  // keel up
  const Real h = 0.2 * std::tan(30 * std::numbers::pi / 180);
  body.position = Vec3(0, 0, h / 3 + 0.02);  // deck 2 cm above the floor
  const int id = engine.add_body(body);
  for (int i = 0; i < 500; ++i) engine.advance(1e-3);
  const BodyState s = engine.state(id);
  // The deck corners, from shape coordinates to the world.
  for (Real x : {-0.2, 0.2}) {
    const Vec3 corner = s.position + s.orientation * (Vec3(x, 0, h) - body.center_of_mass);
    EXPECT_NEAR(corner.z(), 0.0, 1e-4) << x;
  }
  EXPECT_LT(s.linear_velocity.norm(), 1e-3);
}

TEST(Contacts, TwoBoxes2dCollideWithoutInterpenetrating) {
  BulletEngine engine;
  BodyDescription a = make_body("a", Shape::box_2d(0.2, 0.2), 500);
  a.initial_linear_velocity = Vec3(1.0, 0, 0);
  a.contact = ContactParams{0.0, 0.0};
  BodyDescription b = make_body("b", Shape::box_2d(0.2, 0.2), 500);
  b.position = Vec3(0.4, 0, 0);
  b.contact = ContactParams{0.0, 0.0};
  const int ia = engine.add_body(a), ib = engine.add_body(b);
  Real closest = 1;
  for (int i = 0; i < 400; ++i) {
    engine.advance(1e-3);
    closest =
        std::min(closest, engine.state(ib).position.x() - engine.state(ia).position.x() - 0.2);
  }
  EXPECT_GT(closest, -1e-4);
  const Real va = engine.state(ia).linear_velocity.x(), vb = engine.state(ib).linear_velocity.x();
  EXPECT_NEAR(va + vb, 1.0, 1e-9);  // momentum (equal masses)
  EXPECT_NEAR(va, 0.5, 1e-3);       // perfectly inelastic: moving together
  EXPECT_NEAR(vb, 0.5, 1e-3);
  EXPECT_NEAR(engine.state(ia).position.z(), 0.0, 1e-12);
  EXPECT_NEAR(engine.state(ia).orientation.angularDistance(Eigen::Quaterniond::Identity()), 0,
              1e-9);
}

void bounce(const Shape& shape, Real half_height) {
  BulletEngine engine;
  engine.set_gravity(Vec3(0, 0, -kG));
  add_floor(engine, 1.0);
  BodyDescription body = make_body("ball", shape, 500);
  body.contact.restitution = 0.5;  // combined 0.5 * 1.0
  body.position = Vec3(0, 0, half_height + 0.1);
  const int id = engine.add_body(body);
  Real v_in = 0, v_out = 0;
  bool bounced = false;
  for (int i = 0; i < 3000; ++i) {
    engine.advance(1e-4);
    const Real vz = engine.state(id).linear_velocity.z();
    if (!bounced) {
      if (vz < v_in) v_in = vz;
      if (vz > 0) bounced = true;
    }
    if (bounced) v_out = std::max(v_out, vz);
  }
  ASSERT_TRUE(bounced);
  EXPECT_NEAR(v_in, -std::sqrt(2 * kG * 0.1), 0.01);
  EXPECT_NEAR(v_out / -v_in, 0.5, 0.01);  // within 2%
}

TEST(Contacts, RestitutionHalfBox2d) {
  bounce(Shape::box_2d(0.2, 0.1), 0.05);
}
TEST(Contacts, RestitutionHalfCircle2d) {
  bounce(Shape::circle_2d(0.1), 0.1);
}
TEST(Contacts, RestitutionHalfSphere) {
  bounce(Shape::sphere(0.1), 0.1);
}

}  // namespace
}  // namespace floatsph
