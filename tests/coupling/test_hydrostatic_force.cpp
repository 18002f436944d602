// Force transfer at rest: a fixed body in still water feels the buoyancy
// rho0 g V_submerged and no moment, by both force methods (issue 3, item 9).
//
// V_submerged of a discrete shell is the volume of fluid the body displaced:
// the fluid nodes the factory removed, N dp^Dim. The factory matches it to
// the shape's volume (body_shell.h, displaced_fluid), so that V is the
// shape's own volume below the still-water level: exactly for the boxes
// here (faces on lattice cell faces), to a fraction of a percent for a
// circle at a generic place on the lattice. The test checks that premise
// too, then the wrench, averaged over the last half of the run once the
// water is at rest. The pairwise force is the fluid's momentum balance and
// does not depend on where a pressure is sampled; pressure integration
// samples it at the surface points (rigid_body_coupling.h), not at the shell
// particles (dp/2 inside: a box of height H would feel rho g (H - dp)).
//
// Resolution: 2D dp = 0.01 m (box 20 x 10 dp, circle radius 6 dp, water
// 30 dp deep), 3D dp = 0.025 m (box 6 x 6 x 4 dp, water 10 dp deep).
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

using test::CoupledRun;

struct AveragedWrench {
  Vec3 force[2] = {Vec3::Zero(), Vec3::Zero()};  // pairwise, pressure integration
  Vec3 moment[2] = {Vec3::Zero(), Vec3::Zero()};
  Real max_speed = 0;                            // fluid, over the window
  Real rms_speed = 0;                            // fluid, largest over the window
};

const char* method_name(int m) { return m == 0 ? "pairwise" : "pressure_integration"; }
WrenchMethod method_of(int m) {
  return m == 0 ? WrenchMethod::Pairwise : WrenchMethod::PressureIntegration;
}

// Runs to t_end and averages the fluid wrench on body 0 over [t_avg, t_end].
template <int Dim>
AveragedWrench settle_and_average(CoupledRun<Dim>& run, Real t_avg, Real t_end) {
  AveragedWrench a;
  run.bodies->set_reduce_both(true);
  Real T = 0;
  run.run_to(t_end, [&]() {
    if (run.time() <= t_avg) return;
    const Real dt = run.solver->last_dt();
    for (int m = 0; m < 2; ++m) {
      const Wrench& w = run.bodies->last_wrench(0, method_of(m));
      a.force[m] += dt * w.force;
      a.moment[m] += dt * w.moment;
    }
    T += dt;
    const auto& ps = run.particles();
    Real v2 = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid) {
        a.max_speed = std::max(a.max_speed, ps.velocity[i].norm());
        v2 += ps.velocity[i].squaredNorm(), ++n;
      }
    a.rms_speed = std::max(a.rms_speed, std::sqrt(v2 / n));
  });
  for (int m = 0; m < 2; ++m) a.force[m] /= T, a.moment[m] /= T;
  return a;
}

struct Expectation {
  Real volume;         // the shape's volume (area per metre in 2D)
  Real size;           // a length of the body, for the moment
  Real moment_tol;     // |M| / (F size)
  Real volume_tol;     // removed fluid against the volume
  bool check[2];       // which methods are checked (the other is reported)
};

template <int Dim>
void check_buoyancy(const char* what, CoupledRun<Dim>& run, const Expectation& e, Real t_avg,
                    Real t_end) {
  const Real rho = run.scene.fluid.density, g = 9.81;
  const Real expected = rho * g * e.volume;
  // The premise: the fluid removed is the body's volume.
  const auto& ps = run.particles();
  Real lattice_fluid = 1.0;
  for (int d = 0; d < Dim; ++d)
    lattice_fluid *= run.scene.fluid.blocks[0].max[d == Dim - 1 ? 2 : d] -
                     run.scene.fluid.blocks[0].min[d == Dim - 1 ? 2 : d];
  const Real node = std::pow(run.scene.fluid.dp, Dim);
  const Real removed = lattice_fluid / node - static_cast<Real>(ps.count(ParticleKind::Fluid));
  std::printf("[ measured ] %s: removed %.0f fluid nodes = %.5g m^%d, the body %.5g (%+.2f %%)\n",
              what, removed, removed * node, Dim, e.volume, 100.0 * (removed * node / e.volume - 1));
  EXPECT_NEAR(removed * node, e.volume, e.volume_tol * e.volume);

  const AveragedWrench a = settle_and_average(run, t_avg, t_end);
  for (int m = 0; m < 2; ++m) {
    const Vec3& F = a.force[m];
    const Vec3& M = a.moment[m];
    std::printf("[ measured ] %s, %s: F = (%.4f, %.4f, %.4f) N vs rho g V = %.4f N (%+.2f %%), "
                "lateral %.2e F, |M| = %.3e N m = %.2e F L; fluid |v| max %.3g, rms %.3g m/s%s\n",
                what, method_name(m), F.x(), F.y(), F.z(), expected,
                100.0 * (F.z() / expected - 1.0), std::hypot(F.x(), F.y()) / expected, M.norm(),
                M.norm() / (expected * e.size), a.max_speed, a.rms_speed,
                e.check[m] ? "" : " (reported only)");
    if (!e.check[m]) continue;
    EXPECT_NEAR(F.z(), expected, 0.02 * expected) << method_name(m);
    EXPECT_LT(std::hypot(F.x(), F.y()), 0.01 * expected) << method_name(m);
    EXPECT_LT(M.norm(), e.moment_tol * expected * e.size) << method_name(m);
  }
  // At rest: the dynamic pressure of the rms fluid speed, rho v^2 / 2, below
  // 0.1 % of the hydrostatic pressure difference across the body (a few
  // particles next to a curved surface shell still move at ~0.05 m/s).
  EXPECT_LT(0.5 * rho * a.rms_speed * a.rms_speed, 1e-3 * rho * g * e.size);
}

// 2D tank 0.5 m wide, water 0.3 m deep, dp = 0.01 m (50 x 30 nodes).
std::string tank_2d(const std::string& body) {
  return R"(
dimension: 2
time: {end: 0.4}
fluid:
  dp: 0.01
  blocks:
    - box: {min: [0.0, 0.0], max: [0.5, 0.3]}
domain:
  tank: {min: [0.0, 0.0], max: [0.5, 0.4], open_top: true}
output: {particles: false}
bodies:
  - )" + body + "\n";
}

TEST(HydrostaticForce, FixedBox2D) {
  // Box 0.2 x 0.1 fully submerged, faces on lattice cell faces: symmetric,
  // so the moment vanishes to round-off.
  CoupledRun<2> run(tank_2d("{name: box, shape: {type: box, size: [0.2, 0.1]}, "
                            "position: [0.25, 0.15], density: 500, motion: fixed}"));
  check_buoyancy<2>("2D box 0.2 x 0.1 (surface shell)", run, {0.2 * 0.1, 0.2, 1e-9, 1e-12, {true, true}},
                    0.2, 0.4);
}

// A circle of radius 0.06 m (6 dp) at a generic place on the lattice: the
// shell is symmetric only to the lattice's resolution, so the moment is
// small, not zero (measured ~3e-3 F D surface, ~7e-3 F D lattice; bound 1e-2).
const char* kCircle =
    "{name: cyl, shape: {type: circle, radius: 0.06}, position: [0.2533, 0.1517], "
    "density: 500, motion: fixed";

TEST(HydrostaticForce, FixedCircle2DSurfaceShell) {
  // Pressure integration on a surface shell around a curve reads a fluid
  // pressure disturbed by the irregular interface (lateral force a few % of
  // the buoyancy): reported, not checked; the pairwise force is checked.
  CoupledRun<2> run(tank_2d(std::string(kCircle) + "}"));
  check_buoyancy<2>("2D circle r 0.06 (surface shell)", run,
                    {std::numbers::pi * 0.06 * 0.06, 0.12, 1e-2, 0.005, {true, false}}, 0.2, 0.4);
}

TEST(HydrostaticForce, FixedCircle2DLatticeShell) {
  // The seed's placement: shell and fluid on one lattice, the fluid stays
  // regular and both methods hold. The cleared volume is the node count
  // inside the circle (112 nodes here, -1.0 %), which the pairwise force
  // follows (-1.0 %); pressure integration reads the true circle (+1.3 %).
  CoupledRun<2> run(tank_2d(std::string(kCircle) + ", shell: {placement: lattice}}"));
  check_buoyancy<2>("2D circle r 0.06 (lattice shell)", run,
                    {std::numbers::pi * 0.06 * 0.06, 0.12, 1e-2, 0.02, {true, true}}, 0.2, 0.4);
}

TEST(HydrostaticForce, FixedBox3D) {
  // 3D tank 0.35 x 0.35, water 0.25 m deep, dp = 0.025 m; box 0.15 x 0.15 x 0.1.
  CoupledRun<3> run(R"(
dimension: 3
time: {end: 0.3}
fluid:
  dp: 0.025
  blocks:
    - box: {min: [0.0, 0.0, 0.0], max: [0.35, 0.35, 0.25]}
domain:
  tank: {min: [0.0, 0.0, 0.0], max: [0.35, 0.35, 0.3], open_top: true}
output: {particles: false}
bodies:
  - {name: box, shape: {type: box, size: [0.15, 0.15, 0.1]}, position: [0.175, 0.175, 0.125],
     density: 500, motion: fixed}
)");
  check_buoyancy<3>("3D box 0.15 x 0.15 x 0.1 (surface shell)", run,
                    {0.15 * 0.15 * 0.1, 0.15, 1e-9, 1e-12, {true, true}}, 0.15, 0.3);
}

}  // namespace
}  // namespace floatsph
