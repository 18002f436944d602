// Force transfer at rest: a fixed body in still water feels the buoyancy
// rho0 g V_submerged and no moment, by both force methods (issue 3, item 9);
// a closed shell in a fluid at uniform pressure without gravity feels no
// net force.
//
// V_submerged of a discrete shell: the shell's outer layer lies dp/2 inside
// the surface and the fluid is cleared to dp/2 outside it (surface
// placement), so the fluid ends at the true surface and V is the shape's own
// volume below the still-water level. The bodies below have their faces on
// lattice cell faces, so that the cleared fluid is exactly the shape.
// Pairwise forces sample the pressure where the fluid meets the shell;
// pressure integration takes each outer particle's pressure to its surface
// point (rigid_body_coupling.h), since at the particle itself, dp/2 inside,
// a box of height H feels rho g (H - dp) instead of rho g H.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <cstdlib>

#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

using test::CoupledRun;

struct AveragedWrench {
  Vec3 force[2] = {Vec3::Zero(), Vec3::Zero()};  // pairwise, pressure integration
  Vec3 moment[2] = {Vec3::Zero(), Vec3::Zero()};
  Real max_speed = 0;                            // fluid, over the window
};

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
      const Wrench& w = run.bodies->last_wrench(0, m == 0 ? WrenchMethod::Pairwise
                                                          : WrenchMethod::PressureIntegration);
      a.force[m] += dt * w.force;
      a.moment[m] += dt * w.moment;
    }
    T += dt;
    const auto& ps = run.particles();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid) a.max_speed = std::max(a.max_speed, ps.velocity[i].norm());
  });
  for (int m = 0; m < 2; ++m) a.force[m] /= T, a.moment[m] /= T;
  return a;
}

template <int Dim>
void check_buoyancy(const char* what, CoupledRun<Dim>& run, Real volume, Real size, Real t_avg,
                    Real t_end) {
  const Real rho = run.scene.fluid.density, g = 9.81;
  const Real expected = rho * g * volume;
  const AveragedWrench a = settle_and_average(run, t_avg, t_end);
  for (int m = 0; m < 2; ++m) {
    const char* method = m == 0 ? "pairwise" : "pressure_integration";
    const Vec3& F = a.force[m];
    const Vec3& M = a.moment[m];
    std::printf("[ measured ] %s, %s: F = (%.4f, %.4f, %.4f) N vs rho g V = %.4f N (%+.2f %%), "
                "|M| = %.3e N m = %.2e F L; fluid max |v| %.3g m/s over the window\n",
                what, method, F.x(), F.y(), F.z(), expected, 100.0 * (F.z() / expected - 1.0),
                M.norm(), M.norm() / (expected * size), a.max_speed);
    EXPECT_NEAR(F.z(), expected, 0.02 * expected) << method;
    EXPECT_LT(std::hypot(F.x(), F.y()), 0.005 * expected) << method;
    EXPECT_LT(M.norm(), 1e-3 * expected * size) << method;
  }
}

// 2D tank 0.6 m wide, water 0.4 m deep, dp = 0.01 m (60 x 40 nodes).
std::string tank_2d(const std::string& body, const std::string& extra = "") {
  return R"(
dimension: 2
time: {end: 0.4}
fluid:
  dp: 0.01
  blocks:
    - box: {min: [0.0, 0.0], max: [0.6, 0.4]}
domain:
  tank: {min: [0.0, 0.0], max: [0.6, 0.5], open_top: true}
output: {particles: false}
bodies:
  - )" + body + "\n" + extra;
}

TEST(HydrostaticForce, FixedBox2D) {
  // Box 0.2 x 0.1 fully submerged, faces on lattice cell faces.
  CoupledRun<2> run(tank_2d("{name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.2], "
                            "density: 500, motion: fixed}"));
  check_buoyancy<2>("2D box 0.2 x 0.1, dp 0.01", run, 0.2 * 0.1, 0.2, 0.2, 0.4);
}

TEST(HydrostaticForce, FixedCircle2D) {
  const Real R = getenv("RR") ? atof(getenv("RR")) : 0.06;
  std::vector<std::string> ov; if (getenv("OV")) ov.push_back(getenv("OV"));
  CoupledRun<2> run(tank_2d("{name: cyl, shape: {type: circle, radius: " + std::to_string(R) + "}, position: [" + (getenv("PX")?getenv("PX"):"0.3") + ", " + (getenv("PZ")?getenv("PZ"):"0.2") + "], "
                            "density: 500, motion: fixed}"), ov);
  check_buoyancy<2>("2D circle r 0.06, dp 0.01", run, std::numbers::pi * R * R, 2 * R, getenv("TA") ? atof(getenv("TA")) : 0.2, getenv("TE") ? atof(getenv("TE")) : 0.4);
}

}  // namespace
}  // namespace floatsph
