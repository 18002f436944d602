// With pairwise forces, fluid + free body linear momentum is conserved to
// round-off (issue 3, item 9): gravity off, a free circle moving at 0.5 m/s
// through a blob of fluid that never reaches the tank walls (its wall
// particles have no fluid neighbour, so nothing outside fluid + body acts).
//
// Why it is exact with the explicit coupling: both integrators update the
// fluid velocities with the forces of their last (half-step) evaluation
// only, v^{n+1} = v^n + dt a^{n+1/2} (predictor-corrector: 2 v^{n+1/2} - v^n,
// the same), and the coupling hands the body the time integral of the
// pairwise shell forces of that same evaluation, sum_k dt_k F_k, which the
// engine turns into M dV = sum_k dt_k F_k (semi-implicit Euler; with
// internal sub-steps the impulse is split, not changed). The pair forces are
// antisymmetric (sph/fluid_forces.h), so the body gains exactly what the
// fluid loses, step by step or interval by interval. The body's position
// within an interval is extrapolated, which changes the forces but not
// their balance. Angular momentum is not exactly conserved (the
// symplectic drift moves the fluid with v^{n+1}, and shells are placed
// from an extrapolated pose); it is reported.
//
// The added-mass stabilisation (coupling/added_mass.h) gives the body
// M (a_old - a_new) dt per interval beyond the fluid's impulse: the exact
// tests turn it off (coupling.added_mass: none); with it on, the drift is
// measured and bounded by its own rule, |sum M (a_old - a_new) dt|.
//
// Resolution: dp = 0.01 m, blob 0.4 x 0.4 m (1600 particles), circle radius
// 0.05 m; 300 steps.
#include <cmath>
#include <cstdio>

#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

std::string blob_scene(const std::string& scheme, int interval, const std::string& engine,
                       const std::string& added_mass) {
  return R"(
dimension: 2
gravity: [0, 0]
time: {end: 1}
fluid:
  dp: 0.01
  sound_speed: 10
  blocks:
    - box: {min: [0.3, 0.3], max: [0.7, 0.7]}
domain:
  tank: {min: [0.0, 0.0], max: [1.0, 1.0]}
output: {particles: false}
scheme: )" +
         scheme + R"(
coupling: {force: pairwise, interval_steps: )" +
         std::to_string(interval) + ", engine: " + engine + ", added_mass: " + added_mass + R"(}
bodies:
  - {name: ball, shape: {type: circle, radius: 0.05}, position: [0.4217, 0.5031],
     density: 500, velocity: [0.5, 0.1], angular_velocity: 2.0}
)";
}

struct Exchange {
  Vec3 velocity = Vec3::Zero();  // the body's at the end
  Real drift = 0, final_drift = 0, stabilisation_impulse = 0, momentum = 0;
};

// Runs the blob; with added_mass "none" expects exact conservation.
Exchange check_momentum(const std::string& scheme, int interval, const std::string& engine,
                        const std::string& added_mass = "none") {
  SCOPED_TRACE(scheme + ", interval " + std::to_string(interval) + ", " + engine + ", " +
               added_mass);
  test::CoupledRun<2> run(blob_scene(scheme, interval, engine, added_mass));
  const BodyEngine& e = run.bodies->engine();
  const Real M = run.scene.bodies[0].mass;
  auto total = [&]() {
    return Vec3(test::fluid_momentum(run.particles()) + M * e.state(0).linear_velocity);
  };
  auto angular = [&]() {
    const auto& ps = run.particles();
    Real L = 0.0;  // about the origin, y component
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid)
        L += ps.mass[i] * to_world3<2>(ps.position[i]).cross(to_world3<2>(ps.velocity[i])).y();
    const BodyState s = e.state(0);
    const Real I = run.scene.bodies[0].mass * 0.5 * 0.05 * 0.05;
    return L + M * s.position.cross(s.linear_velocity).y() + I * s.angular_velocity.y();
  };
  const Vec3 P0 = total();
  const Real L0 = angular();
  const Vec3 V0 = e.state(0).linear_velocity;
  Real drift = 0.0, dL = 0.0, fluid_gain = 0.0;
  Vec3 stabilisation = Vec3::Zero();  // sum of M (a_old - a_new) dt over the intervals
  Vec3 a_old = e.state(0).linear_acceleration;
  Real t_start = 0.0;
  int steps = 0;
  run.run_to(0.0905, [&]() {
    ++steps;
    // Compare at interval ends, when the body has received the impulse.
    if (steps % interval == 0) {
      const Vec3 a_new = e.state(0).linear_acceleration;
      stabilisation += run.bodies->added_inertia(0).mass * (a_old - a_new) * (run.time() - t_start);
      a_old = a_new;
      t_start = run.time();
      drift = std::max(drift, (total() - P0).norm());
      dL = std::max(dL, std::abs(angular() - L0));
      fluid_gain = std::max(fluid_gain, test::fluid_momentum(run.particles()).norm());
    }
  });
  (void)fluid_gain;
  const Vec3 V = e.state(0).linear_velocity;
  const auto& ps = run.particles();
  // No fluid particle came within the kernel support of a wall.
  Real closest = 1e30;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid)
      for (int d = 0; d < 2; ++d)
        closest = std::min({closest, ps.position[i][d], 1.0 - ps.position[i][d]});
  std::printf(
      "[ measured ] momentum, %s, interval %d, %s: %d steps to t = %.4f s; body velocity "
      "(%.4f, %.4f) -> (%.4f, %.4f) m/s, fluid gained |P_f| up to %.4f N s/m; "
      "max |P - P0| = %.2e N s/m = %.2e of M |V0|; angular momentum drift %.2e of L0\n",
      scheme.c_str(), interval, engine.c_str(), steps, run.time(), V0.x(), V0.z(), V.x(), V.z(),
      fluid_gain, drift, drift / (M * V0.norm()), dL / std::abs(L0));
  EXPECT_GT(closest, 2.0 * run.solver->options().h + 0.1);
  // The exchange is real: the body lost a visible part of its momentum.
  EXPECT_GT((V - V0).norm(), 0.02 * V0.norm());
  EXPECT_GT(fluid_gain, 0.02 * M * V0.norm());
  Exchange x;
  x.velocity = V;
  x.drift = drift;
  x.final_drift = (total() - P0).norm();
  x.stabilisation_impulse = stabilisation.norm();
  x.momentum = M * V0.norm();
  if (added_mass == "none") {
    EXPECT_LT(drift, 1e-13 * M * V0.norm());
  } else {
    // Everything the body gained beyond the fluid's impulse is the
    // stabilisation's own term, to round-off.
    EXPECT_NEAR(x.final_drift, x.stabilisation_impulse, 1e-9 * M * V0.norm());
    std::printf(
        "[ measured ] with the added-mass stabilisation: momentum drift at the end "
        "%.2e of M |V0| (its own term %.2e), largest on the way %.2e\n",
        x.final_drift / x.momentum, x.stabilisation_impulse / x.momentum, x.drift / x.momentum);
  }
  return x;
}

TEST(MomentumConservation, ModernIntervalOneBullet) {
  const Vec3 V = check_momentum("modern", 1, "bullet").velocity;
  // And the exchange is the right one: started impulsively, the circle
  // shares its momentum with its potential-flow added mass rho pi R^2, so it
  // goes on at V0 M / (M + rho pi R^2) (here 0.1667 m/s along x).
  const Real M = 500 * M_PI * 0.05 * 0.05, ma = 1000 * M_PI * 0.05 * 0.05;
  std::printf(
      "[ measured ] circle after the impulsive start: vx = %.4f m/s, added-mass theory "
      "%.4f m/s\n",
      V.x(), 0.5 * M / (M + ma));
  EXPECT_NEAR(V.x(), 0.5 * M / (M + ma), 0.1 * 0.5 * M / (M + ma));
}
TEST(MomentumConservation, PaperIntervalTenAnalytic) {
  check_momentum("paper", 10, "analytic");
}

// With the stabilisation (the default) the body takes the same path: the
// momentum it gains beyond the fluid's impulse is exactly the scheme's
// M (a_old - a_new) dt, and the end velocity matches the exact run's.
TEST(MomentumConservation, AddedMassStabilisationDriftIsItsOwnTerm) {
  const Exchange exact = check_momentum("modern", 1, "bullet");
  const Exchange stab = check_momentum("modern", 1, "bullet", "displaced");
  EXPECT_NEAR(stab.velocity.x(), exact.velocity.x(), 0.05 * std::abs(exact.velocity.x()));
  EXPECT_GT(stab.stabilisation_impulse, 0);
}

}  // namespace
}  // namespace floatsph
