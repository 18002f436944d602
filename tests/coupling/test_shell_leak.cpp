// No fluid gets inside a small body's surface shell (issue #11): a light
// cylinder 6 dp across (dp = 0.02 m, rho_b/rho = 0.5, modern preset, the
// stress row light_pw_rb050_i01_modern) rising for 0.2 s, the fluid counted
// against the TRUE circle (centre from the body's pose), not the shell.
// Before the shell kept its inner layers (coupling/body_shell.cpp: the layer
// 1.5 dp deep had 1 particle of 19), 2 particles were more than dp/2 inside
// by t = 0.2 s (1 at 0.1 s), the deepest 1.5 dp.
#include <algorithm>
#include <cstdio>

#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

TEST(ShellLeak, NoFluidInsideASmallCylinder) {
  test::CoupledRun<2> run(R"(
dimension: 2
time: {end: 0.2}
fluid: {dp: 0.02, sound_speed: auto, blocks: [{box: {min: [0.0, 0.0], max: [0.6, 0.45]}}]}
domain: {tank: {min: [0.0, 0.0], max: [0.6, 0.8], open_top: true}}
scheme: {preset: modern}
coupling: {interval_steps: 1, force: pairwise}
bodies:
  - {name: cylinder, shape: {type: circle, radius: 0.06}, position: [0.3, 0.21], density: 500.0,
     motion: free}
)");
  const Real dp = 0.02, R = 0.06;
  int worst_count = 0, checks = 0;
  Real deepest = -1e30;  // largest depth of a fluid particle inside the surface, dp
  Real rise = 0.0;
  const Vec3 start = run.bodies->pose_at(0, 0.0).center;
  auto count_inside = [&] {
    const Vec3 c = run.bodies->pose_at(0, run.time()).center;
    rise = c.z() - start.z();
    const auto& ps = run.particles();
    int inside = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Fluid) continue;
      const Real depth = (R - (to_world3<2>(ps.position[i]) - c).norm()) / dp;
      deepest = std::max(deepest, depth);
      inside += depth > 0.5;  // behind the outer shell layer
    }
    worst_count = std::max(worst_count, inside);
    ++checks;
  };
  count_inside();
  int steps = 0;
  ASSERT_TRUE(run.run_to(0.2, [&] {
    if (++steps % 10 == 0) count_inside();
  }));
  count_inside();
  std::printf(
      "[ measured ] light cylinder 6 dp across, 0.2 s (%d steps, rose %.3f m): at most %d "
      "fluid particles more than dp/2 inside the circle over %d checks; the deepest "
      "fluid particle %.2f dp inside the surface (negative: outside)\n",
      steps, rise, worst_count, checks, deepest);
  EXPECT_GT(rise, 0.02);  // it rises (rho_b/rho = 0.5): the fluid moves past it
  EXPECT_EQ(worst_count, 0);
  EXPECT_LT(deepest, 0.5);
}

}  // namespace
}  // namespace floatsph
