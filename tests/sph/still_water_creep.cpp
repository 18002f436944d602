// Still water over 10 s with Fourtakas density diffusion at a low sound
// speed (c0 = 10 sqrt(2 g H), the `auto` rule): the pressure must not creep.
// With the hydrostatic term expanded about p = 0 (as published) the part of
// the hydrostatic gradient it leaves, (1 + p/B)^(1 - 1/gamma) - 1 (3 % at the
// bottom here), was diffused as if dynamic and the pressure 2h above the
// floor rose by 0.56 % of rho g H in 8 s (1.1 Pa/s, steadily, to +4.7 % at
// 60 s); about the particle's own pressure it holds (sph/density_diffusion.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sph/fluid_solver.h"
#include "sph/lattice.h"
#include "sph/probes.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

TEST(StillWaterCreep, FourtakasAtLowSoundSpeedHoldsThePressure) {
  const Real dp = 0.02, W = 0.4, H = 0.2, g = 9.81;
  SchemeOptions<2> o;
  o.kernel = KernelType::WendlandC2;
  o.viscosity = ViscosityType::Artificial;
  o.alpha = 0.01;
  o.boundary_viscosity_factor = 0.0;
  o.diffusion = DiffusionType::Fourtakas;
  o.delta = 0.1;
  o.boundary = BoundaryType::Adami;
  o.integrator = IntegratorType::Symplectic;
  o.dp = dp;
  o.h = 1.5 * dp;
  o.c0 = 10.0 * std::sqrt(2.0 * g * H);
  o.gravity = Vec<2>(0.0, -g);

  const ParticleSet<2> ps = test::still_water_tank(o, W, H);

  FluidSolver<2> solver(o, ps);
  solver.set_bounds(Vec<2>(-0.1, -0.1), Vec<2>(W + 0.1, H + 0.2));
  ProbeSpec<2> spec;
  spec.kind = ProbeKind::Pressure;
  spec.at = Vec<2>(0.5 * W, 2.0 * o.h);
  const auto probe = make_probe<2>(spec, o.kernel, o.h, dp);
  auto pressure_at = [&](Real t) {
    while (solver.time() < t - 1e-12) solver.step(t - solver.time());
    const auto fault = solver.check_health();
    EXPECT_FALSE(fault.has_value()) << fault->message;
    solver.rebuild_grid();
    return probe->measure(solver.particles(), solver.grid());
  };
  const Real p2 = pressure_at(2.0), p10 = pressure_at(10.0);
  const Real hydrostatic = o.rho0 * g * (H - 2.0 * o.h), scale = o.rho0 * g * H;
  std::printf(
      "[ measured ] still water, c0 = %.1f m/s: p(2h above the floor) %.2f Pa at 2 s, "
      "%.2f Pa at 10 s (hydrostatic %.2f); creep %+.3f %% of rho g H in 8 s\n",
      o.c0, p2, p10, hydrostatic, 100.0 * (p10 - p2) / scale);
  EXPECT_LT(std::abs(p10 - p2), 0.0015 * scale);
  // The settled offset of the coarse wall layer, not a creep: within 1.5 %.
  EXPECT_NEAR(p10, hydrostatic, 0.015 * hydrostatic);
}

}  // namespace
}  // namespace floatsph
