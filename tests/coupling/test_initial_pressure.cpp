// The pressures at t = 0 of a scene with a body (issue 10, defect): the
// fluid at rest starts hydrostatic, p = rho0 g depth, and so must the
// pressures the run writes before its first force evaluation (the t = 0
// probes row and particle snapshot). They once read 0 wherever a body was
// present: the body coupling rebuilds the particle set (removing the fluid
// the body displaces) after the pressures had been set.
//
// Scene: the coupling tests' 2D floating box (water 0.2 m deep, dp = 0.01 m)
// with a pressure probe 0.05 m above the bottom, 0.1 m from the box.
#include <cmath>
#include <cstdio>

#include "sph/equation_of_state.h"
#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

constexpr Real kDepth = 0.2, kG = 9.81, kRho0 = 1000.0;

std::string scene_with_probe() {
  return std::string(test::kFloatingBox2d) + "  - {name: p_low, type: pressure, at: [0.1, 0.05]}\n";
}

TEST(InitialPressure, HydrostaticWithABodyBeforeTheFirstStep) {
  const SceneConfig scene = load_scene_from_string(scene_with_probe(), {}, "test_scene.yaml");
  RunOptions o;
  o.quiet = true;
  Simulation<2> sim(scene, o);
  const auto& ps = sim.solver().particles();
  ASSERT_GT(ps.count(ParticleKind::Body), 0u);
  const TaitEquationOfState eos{kRho0, scene.fluid.sound_speed, scene.fluid.gamma};
  Real worst = 0.0, bottom = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Real z = ps.position[i][1];
    // Every particle: the pressure of its (hydrostatic) density.
    EXPECT_NEAR(ps.pressure[i], eos.pressure(ps.density[i]), 1e-9 * kRho0 * kG * kDepth) << i;
    // Fluid: the depth below the still-water level (0.2 m, beside and
    // under the box alike: the densities are set before the box displaces).
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    const Real expected = kRho0 * kG * (kDepth - z);
    worst = std::max(worst, std::abs(ps.pressure[i] - expected));
    if (z < 0.01) bottom = std::max(bottom, ps.pressure[i]);
    ++checked;
  }
  std::printf(
      "[ measured ] t = 0 with a body: %zu fluid particles, max |p - rho0 g d| = %.3g Pa, "
      "bottom row p = %.1f Pa (rho0 g (H - dp/2) = %.1f Pa)\n",
      checked, worst, bottom, kRho0 * kG * (kDepth - 0.005));
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst, 0.01 * kRho0 * kG * kDepth);
  EXPECT_NEAR(bottom, kRho0 * kG * (kDepth - 0.005), 0.01 * kRho0 * kG * kDepth);
}

TEST(InitialPressure, FirstProbeRowIsHydrostaticWithABody) {
  test::TempDir dir;
  const RunResult r = test::run_simulation(scene_with_probe(), dir.path(), {"time.end=0.001"});
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const test::Table t = test::read_table(dir.path() / "probes.csv");
  ASSERT_GE(t.rows.size(), 2u);
  const auto time = t.column("t"), p = t.column("p_low");
  const Real expected = kRho0 * kG * (kDepth - 0.05);
  std::printf(
      "[ measured ] probe p_low at t = %g s: %.1f Pa, at t = %g s: %.1f Pa "
      "(rho0 g d = %.1f Pa)\n",
      time[0], p[0], time.back(), p.back(), expected);
  EXPECT_EQ(time[0], 0.0);
  EXPECT_NEAR(p[0], expected, 0.03 * expected);
  // The row after the first steps agrees (the fluid is at rest there).
  EXPECT_NEAR(p[0], p.back(), 0.03 * expected);
}

}  // namespace
}  // namespace floatsph
