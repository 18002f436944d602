// summary.json's `diagnostics` (coupling/run_diagnostics.h) on hand-built
// particle sets: fluid found inside a ring of shell particles, the signed
// gaps between two rings and to the tank walls, and the density, mass and
// energy figures against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "coupling/body_shell.h"
#include "coupling/run_diagnostics.h"

namespace floatsph {
namespace {

const Real dp = 0.01, h = 0.015;

// A ring of shell particles (body `body`) of radius R about c, spaced about
// dp, with outward normals.
void add_ring(ParticleSet<2>& ps, const Vec<2>& c, Real R, int body) {
  const int n = static_cast<int>(std::round(2 * std::numbers::pi * R / dp));
  for (int k = 0; k < n; ++k) {
    const Real a = 2 * std::numbers::pi * k / n;
    const Vec<2> nrm(std::cos(a), std::sin(a));
    ps.add(c + R * nrm, Vec<2>::Zero(), 1000, 0.1, ParticleKind::Body, body, nrm);
  }
}

NeighborGrid<2> grid_on(const ParticleSet<2>& ps) {
  NeighborGrid<2> g(2 * h);
  g.build(ps.position);
  return g;
}

// An outline placed with its shape origin (its centre) at c, turned by
// `angle` about y (the 2D plane's normal).
BodyOutline outline_of(const Shape& shape, const Vec<2>& c, Real angle = 0) {
  BodyOutline o;
  o.shape = &shape;
  o.center = to_world3<2>(c);
  o.rotation = Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
  o.reach = 1.0;
  return o;
}

RunDiagnostics<2> diagnostics() {
  return RunDiagnostics<2>(1000, dp, Vec<2>(0, -9.81), Vec<2>(0, 0), Vec<2>(1, 1), true);
}

TEST(RunDiagnostics, FluidMoreThanHalfADpInsideTheOutlineCountsAsInside) {
  ParticleSet<2> ps;
  const Shape circle = Shape::circle_2d(0.1);
  // Inside by 0.6 dp and by 1.5 dp; inside by 0.4 dp (pressed against the
  // shell: not counted); outside by 0.5 dp and 1 dp, and far away.
  for (const Vec<2>& x :
       {Vec<2>(0.5 + 0.1 - 0.006, 0.5), Vec<2>(0.5, 0.5 - 0.1 + 0.015),
        Vec<2>(0.5 - 0.1 + 0.004, 0.5), Vec<2>(0.5 - 0.1 - 0.005, 0.5),
        Vec<2>(0.5 + 0.0707 + 0.007, 0.5 + 0.0707 + 0.007), Vec<2>(0.1, 0.1)})
    ps.add(x, Vec<2>::Zero(), 1000, 0.1, ParticleKind::Fluid);
  // A shell particle deep inside is not fluid.
  ps.add(Vec<2>(0.5, 0.5), Vec<2>::Zero(), 1000, 0.1, ParticleKind::Body, 0, Vec<2>(0, 1));
  EXPECT_EQ(RunDiagnostics<2>::fluid_inside_bodies(ps, {outline_of(circle, Vec<2>(0.5, 0.5))}, dp),
            2);
  // Two bodies: a particle inside both counts once; one beyond every
  // body's reach is not tested.
  const Shape small = Shape::circle_2d(0.05);
  BodyOutline far = outline_of(small, Vec<2>(0.13, 0.1));  // (0.1, 0.1) 2 dp inside
  EXPECT_EQ(RunDiagnostics<2>::fluid_inside_bodies(
                ps, {outline_of(circle, Vec<2>(0.5, 0.5)), outline_of(small, Vec<2>(0.5, 0.5)), far},
                dp),
            3);
  far.reach = 0.02;  // shorter than the 0.03 to the particle at (0.1, 0.1)
  EXPECT_EQ(RunDiagnostics<2>::fluid_inside_bodies(ps, {far}, dp), 0);
}

// A box turned by 30 degrees: points are sided in the shape's own axes.
TEST(RunDiagnostics, TheOutlineFollowsTheBodysPose) {
  const Shape box = Shape::box_2d(0.2, 0.02);  // a plate 2 dp thick
  const Real a = std::numbers::pi / 6;
  const Vec<2> c(0.5, 0.5);
  // Along the plate's long axis (cos a, -sin a) in (x, z) for a turn about
  // +y, and across it: 0.09 along and 0.004 across is inside by 0.6 dp;
  // 0.004 across but 0.11 along is outside; 0.015 across is outside.
  const Vec3 along = Eigen::AngleAxisd(a, Vec3::UnitY()) * Vec3::UnitX();
  const Vec3 across = Eigen::AngleAxisd(a, Vec3::UnitY()) * Vec3::UnitZ();
  auto at = [&](Real u, Real w) {
    return Vec<2>(c + from_world3<2>(u * along + w * across));
  };
  ParticleSet<2> ps;
  for (const Vec<2>& x : {at(0.09, 0.004), at(-0.05, -0.003), at(0.11, 0.004), at(0.0, 0.015)})
    ps.add(x, Vec<2>::Zero(), 1000, 0.1, ParticleKind::Fluid);
  EXPECT_EQ(RunDiagnostics<2>::fluid_inside_bodies(ps, {outline_of(box, c, a)}, dp), 2);
  // Unturned, the first two lie 0.042 and 0.022 from the plate's mid-plane.
  EXPECT_EQ(RunDiagnostics<2>::fluid_inside_bodies(ps, {outline_of(box, c, 0)}, dp), 0);
}

// A plate one dp thick: its shell is one merged layer at the mid-plane,
// dp/2 deep, so no fluid gets dp/2 inside it; fluid counts from dp/4
// (half its inner depth, which the shell records).
TEST(RunDiagnostics, InsideAThinPlateCountsFromHalfItsDepth) {
  const Shape plate = Shape::box_2d(0.2, dp);
  ShellPlacement placement;
  placement.dp = dp;
  const BodyShell shell =
      build_shell(plate, Vec3::Zero(), Vec3::Zero(), Eigen::Quaterniond::Identity(), placement);
  EXPECT_NEAR(shell.inner_depth, 0.5 * dp, 0.05 * dp);
  BodyOutline o = outline_of(plate, Vec<2>(0.5, 0.5));
  o.inner_depth = shell.inner_depth;
  EXPECT_NEAR(RunDiagnostics<2>::counted_depth(o, dp), 0.25 * dp, 0.03 * dp);
  ParticleSet<2> ps;
  // 0.1 dp from the mid-plane (0.4 dp inside) and 0.3 dp from it (0.2 dp in).
  ps.add(Vec<2>(0.5, 0.5 + 0.001), Vec<2>::Zero(), 1000, 0.1, ParticleKind::Fluid);
  ps.add(Vec<2>(0.52, 0.5 - 0.003), Vec<2>::Zero(), 1000, 0.1, ParticleKind::Fluid);
  EXPECT_EQ(RunDiagnostics<2>::fluid_inside_bodies(ps, {o}, dp), 1);
  // A thick body keeps dp/2: a circle 10 dp across reads its radius.
  const BodyShell disc = build_shell(Shape::circle_2d(0.05), Vec3::Zero(), Vec3::Zero(),
                                     Eigen::Quaterniond::Identity(), placement);
  EXPECT_NEAR(disc.inner_depth, 0.05, 0.003);
}

TEST(RunDiagnostics, InnerLayersAreNotTheSurface) {
  ParticleSet<2> ps;
  add_ring(ps, Vec<2>(0.5, 0.5), 0.1, 0);
  const std::size_t n_outer = ps.size();
  add_ring(ps, Vec<2>(0.5, 0.5), 0.1 - dp, 0);
  add_ring(ps, Vec<2>(0.5, 0.5), 0.1 - 2 * dp, 0);
  // Fluid between the outer ring and the first inner one: in front of the
  // inner ring's planes, behind the surface.
  ps.add(Vec<2>(0.5 + 0.1 - 0.004, 0.5), Vec<2>::Zero(), 1000, 0.1, ParticleKind::Fluid);
  const auto g = grid_on(ps);
  const auto outer = RunDiagnostics<2>::outer_layer(ps, g, dp);
  int flagged = 0;
  for (std::size_t i = 0; i < ps.size() - 1; ++i) flagged += outer[ps.id[i]];
  EXPECT_EQ(flagged, static_cast<int>(n_outer));
  for (std::size_t i = 0; i < n_outer; ++i) EXPECT_TRUE(outer[ps.id[i]]) << i;
}

// A square shell (side 0.1, a particle every dp, corners with the diagonal
// normal): fluid beside a corner is nearest the corner or the other face's
// particle, yet outside; fluid just inside a face near the corner is inside.
TEST(RunDiagnostics, FluidBesideACornerIsOutside) {
  ParticleSet<2> ps;
  const Real a = 0.05;
  const Vec<2> c(0.5, 0.5);
  for (int k = -5; k <= 5; ++k) {
    const Real s = k * dp;
    const bool corner = std::abs(k) == 5;
    auto add = [&](Vec<2> x, Vec<2> n) {
      ps.add(c + x, Vec<2>::Zero(), 1000, 0.1, ParticleKind::Body, 0, n.normalized());
    };
    add(Vec<2>(s, -a), corner ? Vec<2>(k > 0 ? 1 : -1, -1) : Vec<2>(0, -1));
    add(Vec<2>(s, a), corner ? Vec<2>(k > 0 ? 1 : -1, 1) : Vec<2>(0, 1));
    if (!corner) {
      add(Vec<2>(-a, s), Vec<2>(-1, 0));
      add(Vec<2>(a, s), Vec<2>(1, 0));
    }
  }
  // 0.3 dp below the bottom face, 0.4 dp in from the corner: nearest the
  // corner particle, whose diagonal plane has it behind (by 0.07 dp), but in
  // front of the bottom face's plane; 0.2 dp beside the right face, 0.45 dp
  // above the corner; and inside, 0.3 dp from both faces.
  const Vec<2> below = c + Vec<2>(a - 0.004, -a - 0.003);
  const Vec<2> beside = c + Vec<2>(a + 0.002, -a + 0.0045);
  const Vec<2> inside = c + Vec<2>(a - 0.003, -a + 0.003);
  for (const Vec<2>& x : {below, beside, inside})
    ps.add(x, Vec<2>::Zero(), 1000, 0.1, ParticleKind::Fluid);
  const auto g = grid_on(ps);
  const auto outer = RunDiagnostics<2>::outer_layer(ps, g, dp);
  std::vector<Real> d;
  std::vector<char> under;
  RunDiagnostics<2>::plane_distances(below, -1, ps, g, outer, dp, d, under);
  EXPECT_NEAR(d[0], 0.003, 1e-12);  // the bottom face's plane
  RunDiagnostics<2>::plane_distances(beside, -1, ps, g, outer, dp, d, under);
  EXPECT_NEAR(d[0], 0.002, 1e-12);
  RunDiagnostics<2>::plane_distances(inside, -1, ps, g, outer, dp, d, under);
  EXPECT_NEAR(d[0], -0.003, 1e-12);
}

TEST(RunDiagnostics, SignedGapsBetweenRingsAndToTheWalls) {
  ParticleSet<2> ps;
  add_ring(ps, Vec<2>(0.3, 0.2), 0.1, 0);
  // The second ring 0.19 from the first: the shells overlap by 0.01 (on the
  // line of centres; elsewhere less), up to the spacing of the rings.
  add_ring(ps, Vec<2>(0.49, 0.2), 0.1, 1);
  const auto g = grid_on(ps);
  const Real gap =
      RunDiagnostics<2>::body_body_gap(ps, g, RunDiagnostics<2>::outer_layer(ps, g, dp), dp);
  EXPECT_LT(gap, -0.006);
  EXPECT_GT(gap, -0.012);
  // Centres 0.22 apart: a gap of 0.02 on the line of centres (within 2 h).
  ParticleSet<2> apart;
  add_ring(apart, Vec<2>(0.3, 0.2), 0.1, 0);
  add_ring(apart, Vec<2>(0.52, 0.2), 0.1, 1);
  const auto ga = grid_on(apart);
  const Real apart_gap = RunDiagnostics<2>::body_body_gap(
      apart, ga, RunDiagnostics<2>::outer_layer(apart, ga, dp), dp);
  EXPECT_GT(apart_gap, 0.019);
  EXPECT_LT(apart_gap, 0.0205);
  // Lowest shell point 0.1 above the floor (the ring's particles miss the
  // lowest point by 3e-5); the ring through the left wall by 0.05.
  const auto d = diagnostics();
  EXPECT_NEAR(d.body_wall_gap(apart), 0.1, 1e-4);
  ParticleSet<2> through;
  add_ring(through, Vec<2>(0.05, 0.5), 0.1, 0);
  EXPECT_NEAR(d.body_wall_gap(through), -0.05, 2e-4);
  // The lid of an open tank does not count; a closed one's does.
  ParticleSet<2> high;
  add_ring(high, Vec<2>(0.5, 0.95), 0.1, 0);
  EXPECT_NEAR(d.body_wall_gap(high), 0.4, 1e-12);
  const RunDiagnostics<2> closed(1000, dp, Vec<2>(0, -9.81), Vec<2>(0, 0), Vec<2>(1, 1), false);
  EXPECT_NEAR(closed.body_wall_gap(high), -0.05, 1e-4);
}

TEST(RunDiagnostics, DensityMassAndEnergyFigures) {
  ParticleSet<2> ps;
  ps.add(Vec<2>(0.2, 0.1), Vec<2>(0, 0), 1000, 0.1, ParticleKind::Fluid);
  ps.add(Vec<2>(0.4, 0.3), Vec<2>(2, 0), 1030, 0.1, ParticleKind::Fluid);   // id 1
  ps.add(Vec<2>(0.6, -0.01), Vec<2>(0, 0), 1500, 0.1, ParticleKind::Wall);  // not fluid
  auto d = diagnostics();
  d.observe(0.0, ps);
  // Energy from the floor: 0.1 (9.81 0.1 + 9.81 0.3 + 0.5 4) = 0.5924 J.
  ps.density[1] = 960;  // |rho/rho0 - 1| 0.04 at t = 0.5
  ps.velocity[1] = Vec<2>(0, 0);
  ps.position[0] = Vec<2>(std::nan(""), 0);  // skipped, as the guard names it
  d.observe(0.5, ps);
  const auto j = d.to_json();
  EXPECT_NEAR(j["max_density_deviation"]["value"].get<double>(), 0.04, 1e-12);
  EXPECT_EQ(j["max_density_deviation"]["t"].get<double>(), 0.5);
  EXPECT_EQ(j["max_density_deviation"]["particle"].get<int>(), 1);
  EXPECT_NEAR(j["max_density_deviation"]["at"][2].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(j["fluid_energy"]["start"].get<double>(), 0.5924, 1e-12);
  EXPECT_NEAR(j["fluid_energy"]["end"].get<double>(), 0.1 * 9.81 * 0.3, 1e-12);
  EXPECT_NEAR(j["fluid_energy"]["max"].get<double>(), 0.5924, 1e-12);
  EXPECT_NEAR(j["fluid_mass"]["start"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(j["fluid_mass"]["relative_change"].get<double>(), -0.5, 1e-12);
  EXPECT_EQ(j["since"].get<double>(), 0.0);
  EXPECT_EQ(j["until"].get<double>(), 0.5);
  // No bodies observed: no gaps.
  EXPECT_TRUE(j["min_body_wall_gap"].is_null());
  EXPECT_EQ(j["fluid_inside_bodies"]["max"].get<int>(), 0);
}

}  // namespace
}  // namespace floatsph
