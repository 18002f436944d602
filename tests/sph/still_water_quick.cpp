// A quick hydrostatic tank: the modern scheme keeps still water still and
// the pressure near the bottom hydrostatic over 0.3 s. (The long run lives
// in the integration tests.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sph/fluid_solver.h"
#include "sph/lattice.h"
#include "sph/probes.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

struct StillWaterResult {
  Real max_speed = 0.0, probe = 0.0, expected = 0.0, t = 0.0;
  long steps = 0;
};

StillWaterResult run_still_water(BoundaryType boundary, Real t_end) {
  const Real dp = 0.01, W = 0.4, H = 0.3, g = 9.81;
  SchemeOptions<2> o;
  o.kernel = KernelType::WendlandC2;
  o.viscosity = ViscosityType::Artificial;
  o.alpha = 0.01;
  o.diffusion = DiffusionType::Fourtakas;
  o.delta = 0.1;
  o.boundary = boundary;
  o.integrator = IntegratorType::Symplectic;
  o.dp = dp;
  o.h = 1.5 * dp;
  o.c0 = 20.0;
  o.gravity = Vec<2>(0.0, -g);

  const ParticleSet<2> ps = test::still_water_tank(o, W, H);

  FluidSolver<2> solver(o, ps);
  solver.set_bounds(Vec<2>(-0.1, -0.1), Vec<2>(W + 0.1, H + 0.2));
  StillWaterResult r;
  while (solver.time() < t_end - 1e-12) {
    solver.step(t_end - solver.time());
    if (solver.steps() % 50 == 0) {
      const auto fault = solver.check_health();
      EXPECT_FALSE(fault.has_value()) << fault->message;
      if (fault) return r;
    }
    const auto& p = solver.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::Fluid)
        r.max_speed = std::max(r.max_speed, p.velocity[i].norm());
  }
  solver.rebuild_grid();
  ProbeSpec<2> spec;
  spec.kind = ProbeKind::Pressure;
  spec.at = Vec<2>(0.5 * W, dp);
  const auto probe = make_probe<2>(spec, o.kernel, o.h, dp);
  r.probe = probe->measure(solver.particles(), solver.grid());
  r.expected = o.rho0 * g * (H - dp);
  r.t = solver.time();
  r.steps = solver.steps();
  return r;
}

void check(BoundaryType boundary, const char* name) {
  const Real g = 9.81, H = 0.3;
  const StillWaterResult r = run_still_water(boundary, 0.3);
  std::printf(
      "[ measured ] still water (%s): %ld steps to t = %.3f s; max |v| = %.4g m/s = "
      "%.4f sqrt(gH); bottom probe %.1f Pa vs rho g (H - dp) = %.1f Pa (%+.2f %%)\n",
      name, r.steps, r.t, r.max_speed, r.max_speed / std::sqrt(g * H), r.probe, r.expected,
      100.0 * (r.probe / r.expected - 1.0));
  EXPECT_NEAR(r.t, 0.3, 1e-9);
  EXPECT_LT(r.max_speed, 0.02 * std::sqrt(g * H));
  EXPECT_NEAR(r.probe, r.expected, 0.03 * r.expected);
}

TEST(StillWaterQuick, ModernDbc) {
  check(BoundaryType::Dbc, "dbc");
}
TEST(StillWaterQuick, ModernAdami) {
  check(BoundaryType::Adami, "adami");
}

}  // namespace
}  // namespace floatsph
