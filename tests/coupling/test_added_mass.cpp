// Added-mass stabilisation (coupling/added_mass.h; issue 11, item 2): a
// circle D = 0.1 m released from rest two diameters under the surface of
// water 0.6 m deep in a 1 m tank, dp = D/10, modern preset.
//
// Reference: the potential-flow start-up a = g (rho - rho_b)/(rho_b + C rho)
// in this tank with the free surface phi = 0, C = m_a/(rho pi R^2) = 0.99906
// (tools/floatsph_validation/potential_flow.py: added_mass_coefficient(0.05,
// (0, 0.4), (-0.5, 0), (0.5, 0.6)), 256 circle panels): 8.884 m/s^2 at
// 50 kg/m^3, 3.272 m/s^2 at 500 kg/m^3. The start-up is the quadratic fit of
// z(t) over 0-0.05 s (the drag is still small there: the body reaches
// 0.4 m/s at 50 kg/m^3).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

const char* kLightCylinder = R"(name: light_cylinder
dimension: 2
time: {end: 0.05, output_interval: 0.05, probe_interval: 0.001}
fluid:
  dp: 0.01
  blocks:
    - box: {min: [-0.5, 0.0], max: [0.5, 0.6]}
domain:
  tank: {min: [-0.5, 0.0], max: [0.5, 1.0], open_top: true}
scheme: modern
bodies:
  - {name: cylinder, shape: {type: circle, radius: 0.05}, position: [0.0, 0.4], density: 50,
     motion: free}
output: {particles: false}
)";

struct StartUp {
  int exit_code = 0;
  double acceleration = 0;  // m/s^2, quadratic fit of z(t) over the run
};

// Least-squares z = z0 + c1 t + c2 t^2; returns 2 c2.
double fitted_acceleration(const std::vector<double>& t, const std::vector<double>& z) {
  double s[5] = {0, 0, 0, 0, 0}, b[3] = {0, 0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    double p = 1;
    for (int k = 0; k < 5; ++k) {
      s[k] += p;
      if (k < 3) b[k] += p * (z[i] - z[0]);
      p *= t[i];
    }
  }
  Eigen::Matrix3d A;
  A << s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4];
  const Eigen::Vector3d c = A.ldlt().solve(Eigen::Vector3d(b[0], b[1], b[2]));
  return 2 * c[2];
}

StartUp start_up(double rho_b, int interval, const char* force, const char* model) {
  test::TempDir tmp;
  const RunResult r = test::run_simulation(
      kLightCylinder, tmp.path() / "out",
      {"bodies[0].density=" + std::to_string(rho_b),
       "coupling.interval_steps=" + std::to_string(interval),
       std::string("coupling.force=") + force, std::string("coupling.added_mass=") + model});
  StartUp s;
  s.exit_code = r.exit_code;
  if (r.exit_code != 0) return s;
  const test::Table b = test::read_table(tmp.path() / "out" / "bodies.csv");
  s.acceleration = fitted_acceleration(b.column("t"), b.column("z"));
  std::printf("[ measured ] rho_b %g, interval %d, %s, added mass %s: start-up %.3f m/s^2\n", rho_b,
              interval, force, model, s.acceleration);
  return s;
}

TEST(AddedMass, WithoutItA50KgCircleAtInterval20BlowsUp) {
  // Its added mass is 20 times its mass: the error grows 20-fold per interval.
  EXPECT_EQ(start_up(50, 20, "pairwise", "none").exit_code, 1);
}

TEST(AddedMass, WithItA50KgCircleAtInterval20FollowsPotentialFlow) {
  const double reference = 8.884;
  for (const char* force : {"pairwise", "pressure_integration"}) {
    const StartUp s = start_up(50, 20, force, "displaced");
    ASSERT_EQ(s.exit_code, 0) << force;
    // Measured -6.0 % (pairwise) and -3.6 % (pressure integration) at
    // D/dp = 10: the 0.4 kg/m body feels the fluid's noise.
    EXPECT_NEAR(s.acceleration / reference, 1.0, 0.08) << force;
  }
}

TEST(AddedMass, LeavesAStableBodyAlone) {
  // 500 kg/m^3 (added mass twice the mass) runs without it at interval 1;
  // with it the start-up must not change, nor at interval 20.
  const StartUp bare = start_up(500, 1, "pairwise", "none");
  const StartUp with = start_up(500, 1, "pairwise", "displaced");
  const StartUp slow = start_up(500, 20, "pairwise", "displaced");
  ASSERT_EQ(bare.exit_code, 0);
  ASSERT_EQ(with.exit_code, 0);
  ASSERT_EQ(slow.exit_code, 0);
  EXPECT_NEAR(with.acceleration / bare.acceleration, 1.0, 0.005);  // measured 0.03 %
  EXPECT_NEAR(slow.acceleration / bare.acceleration, 1.0, 0.01);   // measured 0.34 %
  EXPECT_NEAR(with.acceleration / 3.272, 1.0, 0.03);               // measured -1.1 %
}

// The stress suite's light-body row (tools/stress.py, item 2) at 500 kg/m^3:
// D = 0.12 m at dp = 0.02 m two diameters under the surface, pressure
// integration, interval 20. Unstabilised it blew up at t = 0.09 s (a fluid
// particle beside the body at 21 m/s); `auto` now stabilises a body lighter
// than the fluid at intervals over 10 steps.
const char* kStressRow = R"(name: light_pi_rb050_i20
dimension: 2
time: {end: 0.2, output_interval: 0.2, probe_interval: 0.002}
fluid: {dp: 0.02, blocks: [{box: {min: [0.0, 0.0], max: [0.6, 0.45]}}]}
domain: {tank: {min: [0.0, 0.0], max: [0.6, 0.8], open_top: true}}
scheme: modern
coupling: {interval_steps: 20, force: pressure_integration}
bodies:
  - {name: cylinder, shape: {type: circle, radius: 0.06}, position: [0.3, 0.21], density: 500,
     motion: free}
output: {particles: false}
)";

TEST(AddedMass, AutoStabilisesABodyLighterThanTheFluidAtLongIntervals) {
  test::TempDir tmp;
  const RunResult r = test::run_simulation(kStressRow, tmp.path() / "out", {});
  ASSERT_EQ(r.exit_code, 0);
  const test::Table b = test::read_table(tmp.path() / "out" / "bodies.csv");
  double vmax = 0;
  for (std::size_t i = 0; i < b.column("t").size(); ++i)
    vmax = std::max(vmax, std::hypot(b.column("vx")[i], b.column("vz")[i]));
  // Potential flow from rest: 3.3 m/s^2, 0.65 m/s at 0.2 s (less with drag).
  std::printf("[ measured ] 500 kg/m^3 circle, interval 20, auto: largest speed %.3f m/s\n", vmax);
  EXPECT_LT(vmax, 0.8);
  EXPECT_GT(vmax, 0.3);
}

}  // namespace
}  // namespace floatsph
