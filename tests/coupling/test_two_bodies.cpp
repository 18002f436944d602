// Two free boxes dropped into a tank toward each other meet, do not
// interpenetrate (Bullet contacts between the bodies), and both end
// floating (issue 3, item 9). 2D, dp = 0.01 m, boxes 0.15 x 0.08 of density
// 500, 6 cm apart, falling 3 cm onto water 0.2 m deep with +-0.4 m/s toward
// each other (they meet about as they enter the water), restitution 0.2;
// 1.5 s.
#include <array>
#include <cmath>
#include <cstdio>

#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

using test::read_table;
using test::Table;

struct Pose2 {
  Real x, z, angle;  // angle counter-clockwise in the x-z view
};

// Signed distance from point (px, pz) to a box of half sizes (a, b) at pose p.
Real box_distance(const Pose2& p, Real a, Real b, Real px, Real pz) {
  // World -> box: turn by -angle.
  const Real c = std::cos(p.angle), s = std::sin(p.angle);
  const Real dx = px - p.x, dz = pz - p.z;
  const Real u = c * dx + s * dz, w = -s * dx + c * dz;
  const Real qx = std::abs(u) - a, qz = std::abs(w) - b;
  const Real outside = std::hypot(std::max(qx, 0.0), std::max(qz, 0.0));
  return outside + std::min(std::max(qx, qz), 0.0);
}

// Smallest signed distance of either box's corners to the other box: < 0
// when they overlap (for two boxes side by side, a corner goes in first).
Real separation(const Pose2& A, const Pose2& B, Real a, Real b) {
  Real d = 1e30;
  for (int pass = 0; pass < 2; ++pass) {
    const Pose2& P = pass ? B : A;
    const Pose2& Q = pass ? A : B;
    const Real c = std::cos(P.angle), s = std::sin(P.angle);
    for (int k = 0; k < 4; ++k) {
      const Real u = (k & 1 ? a : -a), w = (k & 2 ? b : -b);
      d = std::min(d, box_distance(Q, a, b, P.x + c * u - s * w, P.z + s * u + c * w));
    }
  }
  return d;
}

TEST(TwoBodies, DroppedBoxesMeetDoNotInterpenetrateAndFloat) {
  const char* yaml = R"(
dimension: 2
time: {end: 1.5, output_interval: 1.5, probe_interval: 0.002}
fluid:
  dp: 0.01
  sound_speed: 15
  blocks:
    - box: {min: [0.0, 0.0], max: [0.8, 0.2]}
domain:
  tank: {min: [0.0, 0.0], max: [0.8, 0.45], open_top: true}
output: {particles: false}
bodies:
  - {name: left, shape: {type: box, size: [0.15, 0.08]}, position: [0.325, 0.27], density: 500,
     velocity: [0.4, 0], contact: {restitution: 0.2, friction: 0.3}}
  - {name: right, shape: {type: box, size: [0.15, 0.08]}, position: [0.535, 0.27], density: 500,
     velocity: [-0.4, 0], contact: {restitution: 0.2, friction: 0.3}}
probes:
  - {name: level_left, type: elevation, x: 0.03}
  - {name: level_right, type: elevation, x: 0.77}
)";
  test::TempDir tmp;
  const RunResult r = test::run_simulation(yaml, tmp.path() / "out");
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const Table b = read_table(tmp.path() / "out" / "bodies.csv");
  const Table L = b.where("body", "left"), R = b.where("body", "right");
  ASSERT_EQ(L.rows.size(), R.rows.size());
  const Real a = 0.075, hb = 0.04, dp = 0.01;
  auto pose = [](const Table& t, std::size_t i) {
    const Real qw = t.rows[i][t.col("qw")], qy = t.rows[i][t.col("qy")];
    // 2D: q = (cos(-theta/2), 0, sin(-theta/2), 0) for a counter-clockwise theta.
    return Pose2{t.rows[i][t.col("x")], t.rows[i][t.col("z")], -2.0 * std::atan2(qy, qw)};
  };
  Real min_sep = 1e30, t_meet = -1.0;
  const auto t = L.column("t");
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Real s = separation(pose(L, i), pose(R, i), a, hb);
    if (s < min_sep) min_sep = s;
    if (t_meet < 0 && s < 0.1 * dp) t_meet = t[i];
  }
  // Floating at the end: the mean over the last 0.3 s.
  const Table P = read_table(tmp.path() / "out" / "probes.csv");
  std::vector<Real> level;
  for (std::size_t i = 0; i < P.rows.size(); ++i)
    level.push_back(0.5 * (P.rows[i][P.col("level_left")] + P.rows[i][P.col("level_right")]));
  const Real lvl = test::mean_over(P.column("t"), level, 1.2, 1.5);
  std::printf("[ measured ] two boxes: meet at t = %.3f s, smallest corner separation %.2e m "
              "(%.3f dp), %ld steps; water level %.4f m at the end\n",
              t_meet, min_sep, min_sep / dp, r.steps, lvl);
  EXPECT_GT(t_meet, 0.0) << "the boxes never met";
  EXPECT_GT(min_sep, -0.1 * dp) << "the boxes interpenetrate";
  for (const Table* T : {&L, &R}) {
    const std::string name = T == &L ? "left" : "right";
    const auto tt = T->column("t");
    const Real z = test::mean_over(tt, T->column("z"), 1.2, 1.5);
    const Real fz = test::mean_over(tt, T->column("fz"), 1.2, 1.5);
    const Real m = 500 * 0.15 * 0.08;
    Real max_angle = 0.0;
    for (std::size_t i = 0; i < tt.size(); ++i)
      if (tt[i] >= 1.2) max_angle = std::max(max_angle, std::abs(pose(*T, i).angle));
    const Real draft = lvl - (z - hb);
    std::printf("[ measured ]   %s: mean z %.4f m, draft %.4f m (H/2 = %.3f), mean fluid force "
                "%.2f N vs m g %.2f N, |angle| < %.1f deg over the last 0.3 s\n",
                name.c_str(), z, draft, hb, fz, m * 9.81, max_angle * 180 / M_PI);
    // Floating: partly submerged, not sunk, not flying, the water carrying it.
    EXPECT_GT(draft, 0.25 * 2 * hb) << name;
    EXPECT_LT(draft, 0.75 * 2 * hb) << name;
    EXPECT_NEAR(fz, m * 9.81, 0.2 * m * 9.81) << name;
  }
}

}  // namespace
}  // namespace floatsph
