// Fluid kept out of the bodies (coupling/fluid_exclusion.h, issue #11 items
// 3, 6 and 7): the projection on its own, then the stress row it was built
// for.
#include <cmath>
#include <cstdio>

#include "coupling/fluid_exclusion.h"
#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

constexpr Real kDp = 0.02;

ExcludingBody circle_body(const Shape& s, const Vec3& center, const Vec3& v, const Vec3& w) {
  ExcludingBody b;
  b.outline.shape = &s;
  b.outline.center = center;
  b.outline.reach = s.radius();
  b.outline.inner_depth = s.radius();
  b.velocity = v;
  b.angular_velocity = w;
  b.limit = exclusion_limit(b.outline, kDp);
  return b;
}

TEST(FluidExclusion, TheLimitIsAQuarterDpOrAQuarterOfAThinBodysDepth) {
  const Shape c = Shape::circle_2d(0.06);
  BodyOutline o;
  o.shape = &c;
  o.inner_depth = 0.06;
  EXPECT_DOUBLE_EQ(exclusion_limit(o, kDp), 0.005);
  o.inner_depth = 0.01;  // a plate one dp thick
  EXPECT_DOUBLE_EQ(exclusion_limit(o, kDp), 0.0025);
}

TEST(FluidExclusion, AParticleDeepInsideGoesOntoTheOutlineAndTheBodyTakesItsMomentum) {
  const Shape c = Shape::circle_2d(0.06);
  const Vec3 center(0.3, 0, 0.2);
  // The body moves at (0.1, -0.5) and turns at 2 rad/s about y.
  const ExcludingBody body = circle_body(c, center, Vec3(0.1, 0, -0.5), Vec3(0, 2, 0));
  ParticleSet<2> ps;
  // 0.4 dp inside, on the upper side at 30 degrees from the top, moving
  // down into the body at 2 m/s; a second one 0.2 dp inside (tolerated);
  // a third outside.
  const Real a = M_PI / 6, R = 0.06;
  const Vec3 n(std::sin(a), 0, std::cos(a));
  ps.add(Vec<2>(0.3 + (R - 0.4 * kDp) * n.x(), 0.2 + (R - 0.4 * kDp) * n.z()), Vec<2>(0.3, -2.0),
         1000, 0.4, ParticleKind::Fluid);
  ps.add(Vec<2>(0.3 - (R - 0.2 * kDp), 0.2), Vec<2>(1.0, 0.0), 1000, 0.4, ParticleKind::Fluid);
  ps.add(Vec<2>(0.3, 0.2 - R - 0.5 * kDp), Vec<2>(0.0, 1.0), 1000, 0.4, ParticleKind::Fluid);
  const ParticleSet<2> before = ps;
  const ExclusionResult r = exclude_fluid(ps, {body});
  EXPECT_EQ(r.moved, 1);
  EXPECT_EQ(r.particle, 0);
  EXPECT_NEAR(r.deepest, 0.4 * kDp, 1e-12);
  // Onto the circle, along its normal.
  const Vec3 x = to_world3<2>(ps.position[0]);
  EXPECT_NEAR((x - center).norm(), R, 1e-9);
  EXPECT_NEAR(((x - center) / R - n).norm(), 0, 1e-9);
  // The velocity relative to the surface keeps its tangential part and
  // loses its inward normal part (to the accuracy of the normal, a central
  // difference of the signed distance).
  const Vec3 vb = body.velocity + body.angular_velocity.cross(x - center);
  const Vec3 v0 = to_world3<2>(before.velocity[0]), v1 = to_world3<2>(ps.velocity[0]);
  EXPECT_LT((v0 - vb).dot(n), -1.0);
  EXPECT_NEAR((v1 - vb).dot(n), 0, 1e-9);
  const Vec3 t(n.z(), 0, -n.x());
  EXPECT_NEAR((v1 - vb).dot(t), (v0 - vb).dot(t), 1e-9);
  // Fluid and body together keep their momentum, linear and angular.
  const Vec3 dp_fluid = 0.4 * (v1 - v0);
  EXPECT_NEAR((r.impulse[0] + dp_fluid).norm(), 0, 1e-15);
  EXPECT_NEAR((r.angular_impulse[0] + (x - center).cross(dp_fluid)).norm(), 0, 1e-15);
  EXPECT_LT(r.impulse[0].z(), 0);  // the particle pushed the body down
  // The others are untouched.
  for (int i : {1, 2}) {
    EXPECT_EQ(ps.position[i], before.position[i]);
    EXPECT_EQ(ps.velocity[i], before.velocity[i]);
  }
}

TEST(FluidExclusion, AParticleLeavingTheBodyKeepsItsVelocity) {
  const Shape c = Shape::circle_2d(0.06);
  const ExcludingBody body = circle_body(c, Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero());
  ParticleSet<2> ps;
  ps.add(Vec<2>(0.0, 0.06 - 0.3 * kDp), Vec<2>(0.0, 0.5), 1000, 0.4, ParticleKind::Fluid);
  const ExclusionResult r = exclude_fluid(ps, {body});
  EXPECT_EQ(r.moved, 1);
  EXPECT_NEAR(ps.position[0].y(), 0.06, 1e-12);
  EXPECT_EQ(ps.velocity[0], Vec<2>(0.0, 0.5));
  EXPECT_EQ(r.impulse[0], Vec3::Zero());
}

TEST(FluidExclusion, AParticleInAThinPlatesShellRowIsMovedOut) {
  // A plate 0.5 m x one dp: its one row of shell particles lies at the
  // mid-plane, dp/2 deep, where fluid pressed between two of them sits.
  const Shape plate = Shape::box_2d(0.5, kDp);
  ExcludingBody body;
  body.outline.shape = &plate;
  body.outline.com = plate.centroid();
  body.outline.center = Vec3(1.0, 0, 0.5);
  body.outline.reach = 0.26;
  body.outline.inner_depth = 0.5 * kDp;
  body.limit = exclusion_limit(body.outline, kDp);
  ParticleSet<2> ps;
  ps.add(Vec<2>(1.05, 0.5 + 0.1 * kDp), Vec<2>(0.0, -1.0), 1000, 0.4, ParticleKind::Fluid);
  const ExclusionResult r = exclude_fluid(ps, {body});
  EXPECT_EQ(r.moved, 1);
  EXPECT_NEAR(ps.position[0].y(), 0.5 + 0.5 * kDp, 1e-9);  // out through the nearer face
  EXPECT_NEAR(ps.velocity[0].y(), 0.0, 1e-12);
}

// The stress row entry_cyl7800_v03_modern (item 3): a steel cylinder 6 dp
// across entering water 0.3 m deep at 3 m/s, landing on the floor. Without
// the exclusion one fluid particle ends 0.60 dp inside it, pressed between
// two outer shell particles at impact (FINDINGS.md).
const char* kSteelEntry = R"(
dimension: 2
time: {end: 0.2}
fluid: {dp: 0.02, sound_speed: auto, blocks: [{box: {min: [0.0, 0.0], max: [0.8, 0.3]}}]}
domain: {tank: {min: [0.0, 0.0], max: [0.8, 0.6], open_top: true}}
scheme: {preset: modern}
bodies:
  - {name: body, shape: {type: circle, radius: 0.06}, position: [0.4, 0.38], motion: free,
     velocity: [0, -3], density: 7800}
)";

struct Entry {
  Real deepest = -1e30;  // dp, over the run, after each step
  int moves = 0;
  Real deepest_moved = 0;  // dp
  Real lowest = 1e30;      // the circle's lowest point, m
};

Entry steel_entry(bool exclude) {
  test::CoupledRun<2> run(kSteelEntry,
                          {std::string("coupling.exclude_fluid=") + (exclude ? "true" : "false")});
  Entry e;
  EXPECT_TRUE(run.run_to(0.2, [&] {
    const Vec3 c = run.bodies->pose_at(0, run.time()).center;
    e.lowest = std::min(e.lowest, c.z() - 0.06);
    const auto& ps = run.particles();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid)
        e.deepest = std::max(e.deepest, (0.06 - (to_world3<2>(ps.position[i]) - c).norm()) / kDp);
    e.moves += run.excluded.moved;
    e.deepest_moved = std::max(e.deepest_moved, run.excluded.deepest / kDp);
  }));
  std::printf(
      "[ measured ] steel cylinder at 3 m/s, exclude_fluid %s: the deepest fluid %.2f dp inside "
      "the circle after any step; %d moves, the deepest from %.2f dp; lowest point %.4f m\n",
      exclude ? "on" : "off", e.deepest, e.moves, e.deepest_moved, e.lowest);
  return e;
}

TEST(FluidExclusion, NoFluidEndsInsideASteelCylinderLandingOnTheFloor) {
  const Entry off = steel_entry(false), on = steel_entry(true);
  EXPECT_GT(off.deepest, 0.5);  // the shell alone lets a particle through
  EXPECT_EQ(off.moves, 0);
  EXPECT_LE(on.deepest, 0.25 + 1e-9);
  EXPECT_GT(on.moves, 0);
  EXPECT_LT(on.deepest_moved, 0.35);  // caught as soon as it passes dp/4
  // The cylinder lands on the floor either way (it does not pass through).
  EXPECT_LT(on.lowest, 0.02);
  EXPECT_GT(on.lowest, -0.5 * kDp);
}

}  // namespace
}  // namespace floatsph
