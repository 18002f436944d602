// FluidSolver and integrators on cases with exact answers; the Shepard filter.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sph/fluid_solver.h"
#include "sph/kernels.h"
#include "sph/shepard_filter.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

// Isolated particles (further apart than 2h) under gravity: both integrators
// are exact for a constant acceleration, x = x0 + v0 t + g t^2 / 2.
template <int Dim>
void check_free_fall(IntegratorType integrator) {
  SchemeOptions<Dim> o;
  o.integrator = integrator;
  o.gravity = Vec<Dim>::Zero();
  o.gravity[Dim - 1] = -9.81;
  o.gravity[0] = 1.5;
  ParticleSet<Dim> ps;
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    Vec<Dim> x = Vec<Dim>::Zero(), v = Vec<Dim>::Zero();
    x[0] = 0.1 * (n - i);  // reversed, so that the re-sort permutes them
    x[Dim - 1] = 0.05 * (i % 3);
    v[0] = 0.01 * i;
    v[Dim - 1] = 0.5 - 0.03 * i;
    ps.add(x, v, 1000.0, 0.1, ParticleKind::Fluid);
  }
  const auto x0 = ps.position;
  const auto v0 = ps.velocity;
  FluidSolver<Dim> solver(o, ps);
  for (int s = 0; s < 45; ++s) solver.step(1.0);
  const Real t = solver.time();
  EXPECT_GT(t, 0.0);
  // No pairs: dt = cfl min(sqrt(h / |g|), h / c0).
  EXPECT_NEAR(solver.last_dt(), o.cfl * std::min(std::sqrt(o.h / o.gravity.norm()), o.h / o.c0),
              1e-15);
  const auto& out = solver.particles();
  bool permuted = false;
  for (int i = 0; i < n; ++i) {
    const int id = out.id[i];
    permuted = permuted || id != i;
    EXPECT_EQ(out.index_of_id[id], i);
    const Vec<Dim> x = x0[id] + v0[id] * t + 0.5 * o.gravity * t * t;
    const Vec<Dim> v = v0[id] + o.gravity * t;
    EXPECT_NEAR((out.position[i] - x).norm(), 0.0, 1e-12) << "id " << id;
    EXPECT_NEAR((out.velocity[i] - v).norm(), 0.0, 1e-12) << "id " << id;
    EXPECT_EQ(out.density[i], 1000.0);
  }
  EXPECT_TRUE(permuted);
  EXPECT_FALSE(solver.check_health().has_value());
}

TEST(Solver, FreeFallSymplectic2D) {
  check_free_fall<2>(IntegratorType::Symplectic);
}
TEST(Solver, FreeFallPredictorCorrector2D) {
  check_free_fall<2>(IntegratorType::PredictorCorrector);
}
TEST(Solver, FreeFallSymplectic3D) {
  check_free_fall<3>(IntegratorType::Symplectic);
}
TEST(Solver, FreeFallPredictorCorrector3D) {
  check_free_fall<3>(IntegratorType::PredictorCorrector);
}

TEST(Solver, DtCapAndHealth) {
  SchemeOptions<2> o;
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>::Zero(), Vec<2>(0.1, 0.1), o.dp);
  FluidSolver<2> solver(o, ps);
  EXPECT_DOUBLE_EQ(solver.initial_dt(), o.cfl * o.h / o.c0);
  EXPECT_EQ(solver.step(1e-5), 1e-5);
  EXPECT_EQ(solver.time(), 1e-5);
  EXPECT_FALSE(solver.check_health().has_value());
  solver.set_bounds(Vec<2>(0.0, 0.0), Vec<2>(0.05, 1.0));
  auto fault = solver.check_health();
  ASSERT_TRUE(fault.has_value());
  EXPECT_NE(fault->message.find("escaped"), std::string::npos) << fault->message;
  solver.set_bounds(Vec<2>::Constant(-1.0), Vec<2>::Constant(1.0));
  solver.particles().density[3] = 2500.0;
  fault = solver.check_health();
  ASSERT_TRUE(fault.has_value());
  EXPECT_NE(fault->message.find("density"), std::string::npos) << fault->message;
  solver.particles().density[3] = 1000.0;
  solver.particles().velocity[5][1] = std::numeric_limits<Real>::quiet_NaN();
  fault = solver.check_health();
  ASSERT_TRUE(fault.has_value());
  EXPECT_NE(fault->message.find("non-finite"), std::string::npos) << fault->message;
}

// Shepard: rho_a = sum m_b W / sum (m_b / rho_b) W over every neighbour,
// walls included. A uniform density stays exactly uniform (even at the free
// surface and beside a wall); a wall's density enters its fluid neighbours'
// sums (so a wall never makes the sum one-sided); a field rho0 (1 + eps_a) is
// smoothed towards its mean, the mean is kept to first order; walls untouched.
TEST(Solver, ShepardFilter) {
  const Real dp = 0.01, h = 0.013;
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>::Zero(), Vec<2>(0.2, 0.2), dp);
  ps.add(Vec<2>(-0.005, 0.1), Vec<2>::Zero(), 1000.0, 0.1, ParticleKind::Wall);
  NeighborGrid<2> grid(2.0 * h);
  grid.build(ps.position);
  const CubicSpline<2> k(h);
  apply_shepard_filter(ps, grid, k);
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_NEAR(ps.density[i], 1000.0, 1e-10);
  // A denser wall particle raises the fluid next to it, and only there.
  ps.density.back() = 1234.0;
  apply_shepard_filter(ps, grid, k);
  for (std::size_t i = 0; i + 1 < ps.size(); ++i) {
    const Real dist = (ps.position[i] - ps.position.back()).norm();
    if (dist < 2.0 * h)
      EXPECT_GT(ps.density[i], 1000.0 + 1e-6);
    else
      EXPECT_NEAR(ps.density[i], 1000.0, 1e-10);
    ps.density[i] = 1000.0;
  }
  EXPECT_EQ(ps.density.back(), 1234.0);
  ps.density.back() = 1000.0;

  test::perturb(ps, 0.0, 0.01, 11);
  ps.density.back() = 1000.0;
  Real var0 = 0.0, var1 = 0.0, mean0 = 0.0, mean1 = 0.0;
  const std::size_t nf = ps.size() - 1;
  for (std::size_t i = 0; i < nf; ++i) mean0 += ps.density[i] / nf;
  for (std::size_t i = 0; i < nf; ++i) var0 += std::pow(ps.density[i] - mean0, 2) / nf;
  apply_shepard_filter(ps, grid, k);
  for (std::size_t i = 0; i < nf; ++i) mean1 += ps.density[i] / nf;
  for (std::size_t i = 0; i < nf; ++i) var1 += std::pow(ps.density[i] - mean1, 2) / nf;
  EXPECT_EQ(ps.density.back(), 1000.0);
  EXPECT_LT(var1, 0.2 * var0);  // random noise is mostly removed in one pass
  EXPECT_NEAR(mean1, mean0, 0.1 * std::sqrt(var0));
}

}  // namespace
}  // namespace floatsph
