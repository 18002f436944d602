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
// the lattice no fluid node left on a shell node.
TEST(BodyShell, FactoryPlacesShellsAndClearsFluid) {
  for (const char* layout : {"surface", "lattice"}) {
    SCOPED_TRACE(layout);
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
    Real closest = 1e30, worst_rho = 0.0;
    const TaitEquationOfState eos{1000.0, 20.0, 7.0};
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Body) continue;
      // Still-water level 0.3: hydrostatic density below it, rho0 above.
      const Real depth = std::max(0.0, 0.3 - ps.position[i][1]);
      worst_rho = std::max(worst_rho, std::abs(ps.density[i] - eos.density(1000 * 9.81 * depth)));
      for (std::size_t j = 0; j < ps.size(); ++j)
        if (ps.kind[j] == ParticleKind::Fluid)
          closest = std::min(closest, (ps.position[i] - ps.position[j]).norm());
    }
    std::printf("[ measured ] factory, wedge turned 10 deg, %s shell: closest fluid particle "
                "%.3f dp from the shell; shell density off hydrostatic by %.2e kg/m3 at most\n",
                layout, closest / 0.01, worst_rho);
    EXPECT_GT(closest, (std::string(layout) == "lattice" ? 0.999 : 0.4) * 0.01);
    EXPECT_LT(worst_rho, 0.05);  // the level of the shell's lattice column (within dp/2)
  }
}

}  // namespace
}  // namespace floatsph
