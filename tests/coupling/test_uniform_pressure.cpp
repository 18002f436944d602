// A closed shell in a fluid at uniform pressure, without gravity, feels no
// net force (issue 3, item 9): the body shells of several shapes, both
// placements, built by the scene factory; every particle (fluid, shells,
// walls) then set to one density rho = 1.01 rho0 at rest, and one force
// evaluation. |F| is compared with p x (perimeter or surface area), the
// force on one side alone.
//
// What is exact and what is not:
// - pressure integration: the Shepard-interpolated pressure of a uniform
//   field is uniform, and the surface elements' vector areas close, so F
//   vanishes to round-off for every shape and placement;
// - pairwise forces: the net force is p (2/rho^2) m m sum_{s, f} grad W_sf,
//   which vanishes when shell and fluid together form one lattice (lattice
//   placement: to round-off) and otherwise only to the regularity of the
//   shell-fluid interface (surface placement: bounded here, measured).
//
// Resolution: dp = 0.01 m in 2D (bodies 0.12-0.2 m across), 0.02 m in 3D.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sph/equation_of_state.h"
#include "sph/force_model.h"
#include "sph/neighbor_grid.h"
#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

struct Case {
  const char* name;
  std::string body;  // YAML of the body entry
  Real surface;      // perimeter (2D, per metre) or area (3D)
};

template <int Dim>
std::string scene(const std::string& body) {
  if constexpr (Dim == 2)
    return R"(
dimension: 2
gravity: [0, 0]
time: {end: 1}
fluid:
  dp: 0.01
  sound_speed: 10
  blocks:
    - box: {min: [0.0, 0.0], max: [0.5, 0.5]}
domain:
  tank: {min: [0.0, 0.0], max: [0.5, 0.5]}
bodies:
  - )" + body + "\n";
  return R"(
dimension: 3
gravity: [0, 0, 0]
time: {end: 1}
fluid:
  dp: 0.02
  sound_speed: 10
  blocks:
    - box: {min: [0.0, 0.0, 0.0], max: [0.5, 0.5, 0.5]}
domain:
  tank: {min: [0.0, 0.0, 0.0], max: [0.5, 0.5, 0.5]}
bodies:
  - )" + body + "\n";
}

// Net force on the body at uniform density; returns |F| / (p surface) for
// pairwise and pressure integration.
template <int Dim>
std::array<Real, 2> net_force(const Case& c, const char* placement) {
  test::CoupledRun<Dim> run(scene<Dim>(c.body), {std::string("bodies.0.shell.placement=") + placement});
  auto& ps = run.particles();
  const Real rho = 1.01 * run.scene.fluid.density;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.density[i] = rho;
    ps.velocity[i].setZero();
  }
  const auto& opt = run.solver->options();
  auto model = make_force_model(opt);
  NeighborGrid<Dim> grid(2.0 * opt.h);
  grid.build(ps.position);
  // The surface points of pressure integration, placed as the solver does.
  run.bodies->set_reduce_both(true);
  SurfaceSamples<Dim> samples;
  run.bodies->place_surface_samples(0.0, samples);
  Derivatives<Dim> d;
  model->compute(ps, grid, samples, d);
  const Real p = ps.pressure[0];
  EXPECT_GT(p, 100.0);  // a real pressure: c0^2 * 0.01 rho0 ~ 1000 Pa
  std::array<Real, 2> out{};
  for (int m = 0; m < 2; ++m) {
    const WrenchMethod method = m == 0 ? WrenchMethod::Pairwise : WrenchMethod::PressureIntegration;
    const Wrench w = run.bodies->fluid_wrenches(ps, d, method, 0.0)[0];
    out[m] = w.force.norm() / (p * c.surface);
  }
  // The pairwise force is not nothing: one side alone is of order p surface.
  Real one_side = 0.0;
  const auto& sh = run.bodies->shell(0);
  for (int id : sh.ids) {
    const Vec<Dim>& f = d.boundary_force[ps.index_of_id[id]];
    one_side += std::max<Real>(0.0, f[0]);
  }
  EXPECT_GT(one_side, 0.3 * p * c.surface / (Dim == 2 ? 4 : 6)) << c.name;
  std::printf("[ measured ] %dD %s, %s shell: |F| / (p S) = %.2e pairwise, %.2e pressure "
              "integration (p = %.1f Pa)\n",
              Dim, c.name, placement, out[0], out[1], p);
  return out;
}

// The curved and the pointed 2D bodies, shared by both 2D tests below.
Case circle_2d() {
  return {"circle r 0.06",
          "{shape: {type: circle, radius: 0.06}, position: [0.2533, 0.2517], density: 500, "
          "motion: fixed}",
          2 * std::numbers::pi * 0.06};
}

Case wedge_2d() {
  const Real side = 0.1 / std::cos(30.0 * std::numbers::pi / 180.0);
  return {"wedge b 0.2, 30 deg",
          "{shape: {type: wedge, breadth: 0.2, deadrise_deg: 30}, position: [0.25, 0.25], "
          "density: 500, motion: fixed}",
          0.2 + 2 * side};
}

TEST(UniformPressure, ClosedShells2D) {
  const std::vector<Case> cases = {
      {"box 0.2 x 0.1", "{shape: {type: box, size: [0.2, 0.1]}, position: [0.25, 0.25], "
                        "density: 500, motion: fixed}", 0.6},
      {"box 0.2 x 0.1 turned 17 deg", "{shape: {type: box, size: [0.2, 0.1]}, position: [0.2513, 0.2487], "
                        "angle_deg: 17, density: 500, motion: fixed}", 0.6},
      circle_2d(),
      wedge_2d(),
  };
  for (const Case& c : cases) {
    for (const char* placement : {"surface", "lattice"}) {
      SCOPED_TRACE(std::string(c.name) + " " + placement);
      const auto r = net_force<2>(c, placement);
      EXPECT_LT(r[1], 1e-12);
      if (std::string(placement) == "lattice")
        EXPECT_LT(r[0], 1e-12);
      else  // the frozen lattice's staircase against a smooth shell (see Relaxed...)
        EXPECT_LT(r[0], 0.1);
    }
  }
}

// Surface placement: the fluid lattice ends in a staircase along a smooth
// shell, so at the first evaluation the gap between fluid and shell varies
// along the surface and the pairwise force does not vanish (up to 6 % of
// p S for the 30-degree wedge). The fluid then moves to close the
// imbalance: held at uniform pressure in a closed tank, the fixed body's
// force averaged over 0.05-0.1 s is checked against p S. With DBC shells:
// the fluid settles against the shell's own pressure. (Adami shells, the
// modern preset's default since session 2, relax less: 2.9e-3 of p S for the
// circle and 6.5e-3 for the wedge, measured; not held to this bound.)
TEST(UniformPressure, RelaxedSurfaceShells2D) {
  for (const Case& c : {circle_2d(), wedge_2d()}) {
    SCOPED_TRACE(c.name);
    test::CoupledRun<2> run(scene<2>(c.body), {"scheme.boundary=dbc"});
    auto& ps = run.particles();
    const Real rho = 1.01 * run.scene.fluid.density;
    for (std::size_t i = 0; i < ps.size(); ++i) ps.density[i] = rho;
    Vec3 F = Vec3::Zero(), first = Vec3::Zero();
    Real T = 0.0;
    run.run_to(0.1, [&]() {
      if (run.solver->steps() == 1) first = run.bodies->last_wrench(0).force;
      if (run.time() <= 0.05) return;
      F += run.solver->last_dt() * run.bodies->last_wrench(0).force;
      T += run.solver->last_dt();
    });
    F /= T;
    const Real p = TaitEquationOfState{run.scene.fluid.density, run.scene.fluid.sound_speed, 7.0}
                       .pressure(rho);
    std::printf("[ measured ] 2D %s, surface shell (DBC), uniform p = %.1f Pa: |F| / (p S) = "
                "%.2e at the first step, %.2e averaged over 0.05-0.1 s\n",
                c.name, p, first.norm() / (p * c.surface), F.norm() / (p * c.surface));
    EXPECT_LT(F.norm(), 2e-3 * p * c.surface);
  }
}

TEST(UniformPressure, ClosedShells3D) {
  const Real pi = std::numbers::pi;
  const std::vector<Case> cases = {
      {"box 0.2 x 0.16 x 0.12", "{shape: {type: box, size: [0.2, 0.16, 0.12]}, "
                                "position: [0.25, 0.25, 0.25], density: 500, motion: fixed}",
       2 * (0.2 * 0.16 + 0.2 * 0.12 + 0.16 * 0.12)},
      {"sphere r 0.1", "{shape: {type: sphere, radius: 0.1}, position: [0.2513, 0.2497, 0.2521], "
                       "density: 500, motion: fixed}", 4 * pi * 0.01},
  };
  for (const Case& c : cases) {
    for (const char* placement : {"surface", "lattice"}) {
      SCOPED_TRACE(std::string(c.name) + " " + placement);
      const auto r = net_force<3>(c, placement);
      EXPECT_LT(r[1], 1e-12);
      if (std::string(placement) == "lattice")
        EXPECT_LT(r[0], 1e-12);
      else
        EXPECT_LT(r[0], 0.1);
    }
  }
}

}  // namespace
}  // namespace floatsph
