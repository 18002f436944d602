// Body shells and the fluid they displace (coupling/body_shell.h), without
// running anything: no two shell particles at one place (faces meeting at
// an edge used to put two there), surface elements that close, the
// displaced fluid volume against the body's, and shell and fluid nodes kept
// apart on the lattice.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "coupling/body_shell.h"
#include "sph/equation_of_state.h"
#include "sph/neighbor_grid.h"
#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

const Real dp = 0.01;

ShellPlacement placement(ShellLayout layout, int dim) {
  ShellPlacement p;
  p.layout = layout;
  p.dp = dp;
  p.layers = 3;
  p.dimension = dim;
  p.lattice_origin = Vec3::Zero();
  return p;
}

// Smallest distance between two particles of the shell.
Real closest_pair(const BodyShell& s) {
  NeighborGrid<3> grid(dp);
  grid.build(s.local);
  Real best = 1e30;
  for (std::size_t i = 0; i < s.local.size(); ++i)
    grid.for_each_neighbor(static_cast<int>(i), s.local,
                           [&](int, const Vec3&, Real r2) { best = std::min(best, std::sqrt(r2)); });
  return best;
}

TEST(BodyShell, ParticlesApartAndElementsClosed) {
  struct Case {
    const char* name;
    Shape shape;
  };
  const Case cases[] = {
      {"2D box", Shape::box_2d(0.2, 0.1)},
      {"2D circle", Shape::circle_2d(0.06)},
      {"2D wedge 30 deg", Shape::wedge_2d(0.2, 30.0)},
      {"3D box", Shape::box_3d(Vec3(0.1, 0.08, 0.06))},
      {"sphere", Shape::sphere(0.05)},
  };
  for (const Case& c : cases) {
    for (ShellLayout layout : {ShellLayout::Surface, ShellLayout::Lattice}) {
      SCOPED_TRACE(std::string(c.name) + (layout == ShellLayout::Surface ? " surface" : " lattice"));
      const int dim = c.shape.is_2d() ? 2 : 3;
      const Vec3 com = c.shape.centroid();
      const Vec3 at(0.3037, dim == 3 ? 0.2981 : 0.0, 0.2013);
      const BodyShell s = build_shell(c.shape, com, at, Eigen::Quaterniond::Identity(),
                                      placement(layout, dim));
      ASSERT_FALSE(s.local.empty());
      const Real closest = closest_pair(s);
      Vec3 closure = Vec3::Zero();
      Real area = 0.0;
      for (std::size_t k = 0; k < s.surface_area.size(); ++k) {
        closure += s.surface_area[k] * s.surface_normal[k];
        area += s.surface_area[k];
        EXPECT_NEAR(s.surface_normal[k].norm(), 1.0, 1e-12);
      }
      std::printf("[ measured ] %s %s shell: %zu particles, closest pair %.3f dp; %zu surface "
                  "elements, area %.6g vs %.6g, |sum a n| = %.1e of it\n",
                  c.name, layout == ShellLayout::Surface ? "surface" : "lattice", s.local.size(),
                  closest / dp, s.surface_area.size(), area, c.shape.surface_measure(),
                  closure.norm() / area);
      // Surface layers are dp apart along the normal, points ~dp apart
      // along the surface, crowded points merged below dp/2 (a duplicate
      // would be 0). Lattice nodes are a spacing apart.
      EXPECT_GE(closest, (layout == ShellLayout::Lattice ? 0.999 : 0.5) * dp);
      EXPECT_NEAR(area, c.shape.surface_measure(), 1e-3 * c.shape.surface_measure());
      EXPECT_LT(closure.norm(), 1e-13 * area);
    }
  }
}

// Circles 6, 8 and 12 dp across: every layer of the surface shell keeps its
// points down to dp/2 apart. Merging against every earlier point (kept or
// not) emptied a ring whose points lie under dp/2 apart: the 6 dp circle
// kept 1 of 19 points at 1.5 dp deep (the fluid got through its outer ring,
// issue #11) and the 8 dp circle 1 of 25 at 2.5 dp.
TEST(BodyShell, SmallCircleKeepsItsInnerLayers) {
  struct Case {
    Real radius_dp;
    int layer_count[3];  // shell particles at depth 0.5, 1.5, 2.5 dp
  };
  // Ring of n = round(2 pi R / dp) points at radius r: spacing 2 pi r / n;
  // the points kept at dp/2 apart: all where that is >= dp/2, every other
  // one where it is just under, 4 on the ring of radius dp/2.
  const Case cases[] = {{3.0, {19, 9, 4}}, {4.0, {25, 25, 12}}, {6.0, {38, 38, 38}}};
  for (const Case& c : cases) {
    const Shape circle = Shape::circle_2d(c.radius_dp * dp);
    const BodyShell s =
        build_shell(circle, Vec3::Zero(), Vec3(0.3, 0.0, 0.3), Eigen::Quaterniond::Identity(),
                    placement(ShellLayout::Surface, 2));
    int count[3] = {0, 0, 0};
    for (const Vec3& x : s.local) {
      const Real depth = c.radius_dp - x.norm() / dp;  // in dp
      const int layer = static_cast<int>(std::lround(depth - 0.5));
      ASSERT_NEAR(depth, layer + 0.5, 1e-9);
      ASSERT_TRUE(layer >= 0 && layer < 3);
      ++count[layer];
    }
    std::printf(
        "[ measured ] circle %.0f dp across: %d / %d / %d shell particles at 0.5 / 1.5 / "
        "2.5 dp deep (%.1f dp^2 of body)\n",
        2 * c.radius_dp, count[0], count[1], count[2],
        std::numbers::pi * c.radius_dp * c.radius_dp);
    for (int l = 0; l < 3; ++l) EXPECT_EQ(count[l], c.layer_count[l]) << "layer " << l;
    EXPECT_GE(closest_pair(s), 0.5 * dp);
  }
}

// A 30 deg wedge (breadth 0.24 m) at dp = 0.04, 0.02, 0.01 m: every point
// of its outline lies within dp of a shell particle (0.71 dp is the
// distance midway between two outer particles of a flat face), the acute top
// corners too (dropping the offset points past a corner's bisector left them
// 1.58 dp (1.80 at dp 0.04) from the shell; at dp 0.02 the shell spanned
// x = -0.09..0.09 of -0.12..0.12), and the surface layer lies inside the body.
TEST(BodyShell, WedgeShellCoversItsCorners) {
  const Shape wedge = Shape::wedge_2d(0.24, 30.0);
  const Vec3 com = wedge.centroid();
  for (const Real h : {0.04, 0.02, 0.01}) {
    ShellPlacement p = placement(ShellLayout::Surface, 2);
    p.dp = h;
    const BodyShell s =
        build_shell(wedge, com, Vec3(0.4, 0.0, 0.3), Eigen::Quaterniond::Identity(), p);
    const Polygon2& outline = wedge.outline();
    Real worst = 0.0, x_lo = 1e30, x_hi = -1e30;
    for (const Vec3& x : s.local) {
      const Vec3 q = x + com;
      EXPECT_LE(wedge.signed_distance(q), 1e-12);
      EXPECT_NEAR(s.normal[&x - s.local.data()].norm(), 1.0, 1e-12);
      x_lo = std::min(x_lo, q.x()), x_hi = std::max(x_hi, q.x());
    }
    for (std::size_t e = 0; e < outline.size(); ++e) {
      const Vec<2> a = outline[e], b = outline[(e + 1) % outline.size()];
      for (int k = 0; k <= 400; ++k) {
        const Vec3 on = to_world3<2>(Vec<2>(a + (k / 400.0) * (b - a)));
        Real nearest = 1e30;
        for (const Vec3& x : s.local) nearest = std::min(nearest, (x + com - on).norm());
        worst = std::max(worst, nearest);
      }
    }
    std::printf(
        "[ measured ] 30 deg wedge, breadth 0.24 m, dp %.2f: %zu shell particles spanning "
        "x %.3f..%.3f of -0.12..0.12; outline point farthest from the shell %.2f dp\n",
        h, s.local.size(), x_lo, x_hi, worst / h);
    EXPECT_LT(worst, 1.0 * h);
    EXPECT_LT(x_lo, -0.12 + 0.75 * h);
    EXPECT_GT(x_hi, 0.12 - 0.75 * h);
  }
}

// The displaced fluid of a circle of radius 6-10 dp at 200 random places on
// the lattice, against pi R^2: within a fraction of a percent for the
// surface layout (the volume-matched removal), while the lattice layout's
// node count inside the circle scatters by several percent.
TEST(BodyShell, DisplacedFluidMatchesTheVolume) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  Real worst[2] = {0, 0}, mean_abs[2] = {0, 0};
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const Real R = dp * (6.0 + 4.0 * u(rng));
    const Real cx = 0.3 + dp * u(rng), cz = 0.3 + dp * u(rng);
    const Shape circle = Shape::circle_2d(R);
    std::vector<Real> d;
    for (int i = 0; i < 60; ++i)
      for (int k = 0; k < 60; ++k)
        d.push_back(circle.signed_distance(Vec3((i + 0.5) * dp - cx, 0.0, (k + 0.5) * dp - cz)));
    for (int m = 0; m < 2; ++m) {
      const auto removed =
          displaced_fluid(d, placement(m == 0 ? ShellLayout::Surface : ShellLayout::Lattice, 2));
      Real n = 0;
      for (char r : removed) n += r;
      const Real err = n * dp * dp / (std::numbers::pi * R * R) - 1.0;
      worst[m] = std::max(worst[m], std::abs(err));
      mean_abs[m] += std::abs(err) / trials;
    }
  }
  std::printf("[ measured ] displaced fluid of circles R = 6-10 dp at %d places: surface layout "
              "|error| mean %.2f %%, worst %.2f %%; lattice layout (nodes inside) mean %.2f %%, "
              "worst %.2f %%\n",
              trials, 100 * mean_abs[0], 100 * worst[0], 100 * mean_abs[1], 100 * worst[1]);
  EXPECT_LT(worst[0], 0.01);
  EXPECT_LT(mean_abs[0], 0.003);
  EXPECT_GT(worst[1], worst[0]);  // the node count is the coarser estimate
}

// Through the scene factory: fluid removed where the body is, shell
// particles at the hydrostatic density below the still-water level, and on
// the lattice no fluid node left on a shell node. Surface layout: no fluid
// particle closer to a shell particle than its depth under the surface less
// 0.1 dp, i.e. 0.4 dp from the layer dp/2 deep; the particles in the acute
// top corners lie shallower (the wedge is thinner than dp there), so the
// fluid beside them is nearer (0.37 dp from one 0.13 dp deep).
TEST(BodyShell, FactoryPlacesShellsAndClearsFluid) {
  for (const char* layout : {"surface", "lattice"}) {
    SCOPED_TRACE(layout);
    const bool lattice = std::string(layout) == "lattice";
    test::CoupledRun<2> run(std::string(R"(
dimension: 2
time: {end: 1}
fluid:
  dp: 0.01
  sound_speed: 20
  blocks:
    - box: {min: [0.0, 0.0], max: [0.5, 0.3]}
domain:
  tank: {min: [0.0, 0.0], max: [0.5, 0.4], open_top: true}
bodies:
  - {shape: {type: wedge, breadth: 0.2, deadrise_deg: 30}, position: [0.2513, 0.2487],
     angle_deg: 10, density: 400, shell: {placement: )") + layout + "}}\n");
    const auto& ps = run.particles();
    const Shape wedge = Shape::wedge_2d(0.2, 30.0);
    const RigidPose pose = run.bodies->pose_at(0, 0.0);
    Real closest = 1e30, worst_margin = 1e30, shallowest = 1e30, worst_rho = 0.0;
    const TaitEquationOfState eos{1000.0, 20.0, 7.0};
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Body) continue;
      // Still-water level 0.3: hydrostatic density below it, rho0 above.
      const Real depth = std::max(0.0, 0.3 - ps.position[i][1]);
      worst_rho = std::max(worst_rho, std::abs(ps.density[i] - eos.density(1000 * 9.81 * depth)));
      const Vec3 local = pose.rotation.transpose() * (to_world3<2>(ps.position[i]) - pose.center);
      const Real under = -wedge.signed_distance(local + wedge.centroid());
      Real nearest = 1e30;
      for (std::size_t j = 0; j < ps.size(); ++j)
        if (ps.kind[j] == ParticleKind::Fluid)
          nearest = std::min(nearest, (ps.position[i] - ps.position[j]).norm());
      closest = std::min(closest, nearest);
      shallowest = std::min(shallowest, under);
      worst_margin = std::min(worst_margin, nearest - (under - 0.1 * 0.01));
    }
    std::printf("[ measured ] factory, wedge turned 10 deg, %s shell: closest fluid particle "
                "%.3f dp from the shell (shallowest shell particle %.3f dp deep; smallest "
                "distance to the fluid less (depth - 0.1 dp) %.3f dp); shell density off "
                "hydrostatic by %.2e kg/m3 at most\n",
                layout, closest / 0.01, shallowest / 0.01, worst_margin / 0.01, worst_rho);
    if (lattice)
      EXPECT_GT(closest, 0.999 * 0.01);
    else
      EXPECT_GT(worst_margin, 0.0);
    EXPECT_LT(worst_rho, 0.05);  // the level of the shell's lattice column (within dp/2)
  }
}

}  // namespace
}  // namespace floatsph
