// Density diffusion (Molteni & Colagrossi 2009; Fourtakas et al. 2019) through
// the full force model: sign, size, conservation, and the hydrostatic case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sph/density_diffusion.h"
#include "sph/equation_of_state.h"
#include "sph/force_model.h"
#include "sph/kernels.h"
#include "sph/lattice.h"
#include "sph/neighbor_grid.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

constexpr Real kDp = 0.01;
constexpr Real kH = 0.015;  // Wendland, h = 1.5 dp
constexpr Real kAmp = 1.0;  // bump amplitude, kg/m^3
constexpr Real kSigma = 0.04;
const Vec<2> kCentre(0.2, 0.2);

SchemeOptions<2> diffusion_only(DiffusionType model) {
  SchemeOptions<2> o;
  o.kernel = KernelType::WendlandC2;
  o.viscosity = ViscosityType::None;
  o.diffusion = model;
  o.dp = kDp;
  o.h = kH;
  o.c0 = 10.0;
  o.delta = 0.1;
  o.gravity = Vec<2>::Zero();
  return o;
}

// 40 x 40 particles at rest with a Gaussian density bump in the middle.
ParticleSet<2> bump_block() {
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>(0.0, 0.0), Vec<2>(0.4, 0.4), kDp);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Real s2 = (ps.position[i] - kCentre).squaredNorm();
    ps.density[i] = 1000.0 + kAmp * std::exp(-s2 / (2.0 * kSigma * kSigma));
  }
  return ps;
}

// Laplacian of the bump at distance s from its centre (2D).
Real bump_laplacian(Real s) {
  const Real s2 = s * s, sg2 = kSigma * kSigma;
  return kAmp * std::exp(-s2 / (2.0 * sg2)) * (s2 / (sg2 * sg2) - 2.0 / sg2);
}

TEST(Diffusion, MolteniBumpSignAndSize) {
  ParticleSet<2> ps = bump_block();
  ASSERT_EQ(ps.size(), 1600u);
  const auto opt = diffusion_only(DiffusionType::Molteni);
  const auto d = test::evaluate(opt, ps);
  const Real D = opt.delta * opt.h * opt.c0;  // continuum limit: drho/dt = delta h c0 lap(rho)
  const Real lap_max = std::abs(bump_laplacian(0.0));
  int centre_checked = 0, rim_checked = 0;
  Real worst = 0.0;
  for (std::size_t a = 0; a < ps.size(); ++a) {
    const Real s = (ps.position[a] - kCentre).norm();
    const Real rate = d.density_rate[a];
    if (s < 1.1 * kSigma) {
      EXPECT_LT(rate, 0.0) << "peak must lose density, s/sigma " << s / kSigma;
      ++centre_checked;
    }
    if (s > 1.7 * kSigma && s < 3.0 * kSigma) {
      EXPECT_GT(rate, 0.0) << "rim must gain density, s/sigma " << s / kSigma;
      ++rim_checked;
    }
    if (s < 3.0 * kSigma) worst = std::max(worst, std::abs(rate - D * bump_laplacian(s)));
  }
  EXPECT_GT(centre_checked, 10);
  EXPECT_GT(rim_checked, 30);
  std::printf(
      "[ measured ] Molteni bump: rate at peak vs delta h c0 lap(rho): worst deviation "
      "%.4f of max |delta h c0 lap(rho)| = %.3f kg/m3/s\n",
      worst / (D * lap_max), D * lap_max);
  // Discretisation (h/sigma = 0.375) and eta^2 make a few per cent; a wrong
  // coefficient (factor 2) or sign would be 100 %.
  EXPECT_LT(worst, 0.08 * D * lap_max);
  // Velocities are zero: the acceleration comes from pressure only and the
  // continuity term vanishes, so all of drho/dt is diffusion.
  for (std::size_t a = 0; a < ps.size(); ++a) EXPECT_TRUE(d.acceleration[a].allFinite());
}

// sum_a V_a drho_a/dt = 0 exactly (pair terms are antisymmetric once weighted
// by V_a = m_a / rho_a: term_ab V_a = -term_ba V_b), while the unweighted sum
// is not zero (it is -sum (rho_a - rho_b)^2 |K| m / (rho_a rho_b) < 0).
TEST(Diffusion, MolteniVolumeWeightedSumVanishes) {
  for (DiffusionType model : {DiffusionType::Molteni, DiffusionType::Fourtakas}) {
    ParticleSet<2> ps = bump_block();
    // Unequal masses too: the V-weighted identity does not need equal masses.
    for (std::size_t a = 0; a < ps.size(); ++a) ps.mass[a] *= 1.0 + 0.3 * std::sin(1.7 * a);
    const auto d = test::evaluate(diffusion_only(model), ps);
    Real sum_v = 0.0, abs_v = 0.0, sum_plain = 0.0;
    for (std::size_t a = 0; a < ps.size(); ++a) {
      const Real V = ps.mass[a] / ps.density[a];
      sum_v += V * d.density_rate[a];
      abs_v += V * std::abs(d.density_rate[a]);
      sum_plain += ps.mass[a] * d.density_rate[a] / 1000.0;
    }
    std::printf("[ measured ] sum V drho = %.3e of sum V |drho|; sum m drho / rho0 = %.3e\n",
                sum_v / abs_v, sum_plain / abs_v);
    EXPECT_LT(std::abs(sum_v), 1e-10 * abs_v);
    EXPECT_GT(std::abs(sum_plain), 1e3 * std::abs(sum_v));
  }
}

// Without gravity Fourtakas subtracts nothing: identical to Molteni.
TEST(Diffusion, FourtakasWithoutGravityIsMolteni) {
  ParticleSet<2> a = bump_block(), b = bump_block();
  const auto dm = test::evaluate(diffusion_only(DiffusionType::Molteni), a);
  const auto df = test::evaluate(diffusion_only(DiffusionType::Fourtakas), b);
  ASSERT_EQ(dm.density_rate.size(), df.density_rate.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(dm.density_rate[i], df.density_rate[i]);
  // And "none" gives no rate at all (velocities are zero).
  ParticleSet<2> c = bump_block();
  const auto dn = test::evaluate(diffusion_only(DiffusionType::None), c);
  for (Real r : dn.density_rate) EXPECT_EQ(r, 0.0);
}

// Explicit Euler of the density only (positions frozen): the peak decays
// monotonically, like a Gaussian under diffusion with D = delta h c0, and the
// volume-weighted increments sum to zero at every step.
TEST(Diffusion, MolteniEulerDecay) {
  ParticleSet<2> ps = bump_block();
  const auto opt = diffusion_only(DiffusionType::Molteni);
  auto model = make_force_model(opt);
  NeighborGrid<2> grid(2.0 * opt.h);
  grid.build(ps.position);
  Derivatives<2> d;
  const Real dt = 1e-4;
  const int steps = 300;
  Real mass0 = 0.0;
  for (Real m : ps.mass) mass0 += m;
  auto log_sum = [&] {
    Real s = 0.0;
    for (std::size_t a = 0; a < ps.size(); ++a) s += ps.mass[a] * std::log(ps.density[a] / 1000.0);
    return s;
  };
  const Real log0 = log_sum();
  Real peak_prev = 0.0;
  for (Real r : ps.density) peak_prev = std::max(peak_prev, r);
  Real cum = 0.0, cum_abs = 0.0, euler_loss = 0.0, worst_step = 0.0;
  for (int n = 0; n < steps; ++n) {
    model->compute(ps, grid, d);
    Real s = 0.0, sa = 0.0;
    for (std::size_t a = 0; a < ps.size(); ++a) {
      const Real V = ps.mass[a] / ps.density[a];
      const Real inc = dt * d.density_rate[a];
      s += V * inc;
      sa += V * std::abs(inc);
      // Second-order Euler change of sum m ln rho: -m (inc/rho)^2 / 2.
      euler_loss += 0.5 * ps.mass[a] * (inc / ps.density[a]) * (inc / ps.density[a]);
      ps.density[a] += inc;
    }
    worst_step = std::max(worst_step, std::abs(s) / sa);
    cum += s;
    cum_abs += sa;
    Real peak = 0.0;
    for (Real r : ps.density) peak = std::max(peak, r);
    ASSERT_LT(peak, peak_prev) << "step " << n;
    peak_prev = peak;
  }
  EXPECT_LT(worst_step, 1e-10);
  EXPECT_LT(std::abs(cum), 1e-10 * cum_abs);
  // sum m ln rho is conserved by the exact flow (d/dt = sum V drho/dt = 0);
  // explicit Euler changes it by exactly its second-order term.
  const Real dlog = log_sum() - log0;
  std::printf("[ measured ] Euler: change of sum m ln rho %.4e, predicted Euler loss %.4e\n", dlog,
              -euler_loss);
  EXPECT_NEAR(dlog, -euler_loss, 0.02 * euler_loss);
  Real mass = 0.0;
  for (Real m : ps.mass) mass += m;
  EXPECT_EQ(mass, mass0);
  // Gaussian in 2D: peak A sigma^2 / (sigma^2 + 2 D t).
  const Real D = opt.delta * opt.h * opt.c0, t = steps * dt;
  const Real expected = kAmp * kSigma * kSigma / (kSigma * kSigma + 2.0 * D * t);
  const Real peak_excess = peak_prev - 1000.0;
  std::printf("[ measured ] peak excess after %.3f s: %.4f kg/m3 (continuum %.4f)\n", t,
              peak_excess, expected);
  EXPECT_LT(peak_excess, 0.8 * kAmp);
  EXPECT_NEAR(peak_excess, expected, 0.05 * kAmp);
}

// Fourtakas with coeff 1 (rho0 1000, gamma 7) and a pair whose geometric
// factors are 1, so that rate = rho_a - rho_b - hydro (times V_b).
FourtakasDiffusion unit_fourtakas(Real B) {
  FourtakasDiffusion f;
  f.coeff = 1.0;
  f.rho0 = 1000.0;
  f.inv_gamma = 1.0 / 7.0;
  f.rho0_over_B = f.rho0 / B;
  return f;
}
PairScalars<Real> unit_pair() {
  PairScalars<Real> geo;
  geo.r2 = 1.0;
  geo.inv_r2_eta2 = 1.0;  // eta = 0
  geo.F = 1.0;            // rate = (rho_a - rho_b - hydro) * r2 F / r2 * m_b / rho_b
  geo.inv_rho_sum = 1.0 / 2000.0;
  geo.vr = 0.0;
  return geo;
}

// The density difference of a compressible column at rest (grad p = rho g,
// Tait): (rho_b/rho0)^(gamma-1) = (rho_a/rho0)^(gamma-1) - (1 - 1/gamma) x,
// x = rho0 g.r_ab / B; returns rho_a - rho_b for rho_a = rho0 (1 + u)^(1/gamma).
Real compressible_column_difference(Real u, Real x, Real gamma = 7.0) {
  const Real level = std::pow(1.0 + u, 1.0 / gamma);
  const Real rho_b =
      1000.0 * std::pow(std::pow(level, gamma - 1.0) - (1.0 - 1.0 / gamma) * x, 1.0 / (gamma - 1.0));
  return 1000.0 * level - rho_b;
}

// At the free surface (p_a = 0) the hydrostatic term is, to first order, that
// of Fourtakas et al. (2019) as in DualSPHysics,
//   D_a = 2 delta h c0 sum_b (rho_b - rho_a - rho^H_ba) r_ab.grad_a W_ab / (r^2 + eta^2) V_b,
//   rho^H_ba = rho0 ((1 + rho0 |g| z_ab / B)^(1/gamma) - 1), z_ab = z_a - z_b,
// i.e. hydro = -rho^H_ba = rho0 x/gamma + O(x^2); to second order it is the
// compressible column's (the published form takes p_b - p_a = rho0 g z_ab,
// a column of density rho0, which the momentum equation does not hold).
TEST(Diffusion, FourtakasHydrostaticTermAtTheSurfaceIsTheCompressibleColumn) {
  const Real c0 = 20.0, g = 9.81;
  const Real B = c0 * c0 * 1000.0 / 7.0;
  const FourtakasDiffusion f = unit_fourtakas(B);
  const PairScalars<Real> geo = unit_pair();
  const Vec<2> gravity(0.0, -g);
  for (Real dz : {-0.03, -0.01, 0.005, 0.02, 0.03}) {
    const Vec<2> r(0.004, dz);
    // rho_a == rho_b, m_b / rho_b = 1
    const Real hydro = -f.rate(geo, 0.0, 1.0, gravity.dot(r));
    const Real x = f.rho0_over_B * gravity.dot(r);
    const Real rho_h_ba = f.rho0 * (std::pow(1.0 + f.rho0 * g * dz / B, 1.0 / 7.0) - 1.0);
    // Below (dz < 0) the hydrostatic density is higher: rho^H_a - rho^H_b > 0.
    EXPECT_EQ(hydro > 0.0, dz < 0.0) << "dz " << dz;
    // First order: rho0 x / gamma, the published form's.
    EXPECT_NEAR(hydro, f.rho0 * x / 7.0, f.rho0 * x * x) << "dz " << dz;
    EXPECT_NEAR(hydro, -rho_h_ba, f.rho0 * x * x) << "dz " << dz;
    // Second order: the compressible column, which the published form misses
    // by rho0 x^2 / (2 gamma^2).
    // The expansion's third-order error is measured at 0.027 rho0 |x|^3.
    const Real exact = compressible_column_difference(0.0, x);
    EXPECT_NEAR(hydro, exact, 0.05 * f.rho0 * std::abs(x * x * x)) << "dz " << dz;
    EXPECT_NEAR(-rho_h_ba - exact, f.rho0 * x * x / 98.0, 0.05 * f.rho0 * x * x / 98.0)
        << "dz " << dz;
  }
}

// About the particle's own pressure p_a (u = p_a / B): the compressible
// column's difference to second order; the form about p = 0 with rho0 g
// misses it by about (1 + u)^(1 - 2/gamma) - 1 of itself.
TEST(Diffusion, FourtakasHydrostaticTermAboutTheParticlesPressure) {
  const Real c0 = 20.0, g = 9.81;
  const Real B = c0 * c0 * 1000.0 / 7.0;
  const FourtakasDiffusion f = unit_fourtakas(B);
  const PairScalars<Real> geo = unit_pair();
  const Vec<2> gravity(0.0, -g);
  for (Real u : {0.01, 0.035, 0.1}) {
    for (Real dz : {-0.03, 0.02}) {
      const Vec<2> r(0.004, dz);
      const Real x = f.rho0_over_B * gravity.dot(r);
      const Real local = 1.0 / (1.0 + u);
      const Real hydro =
          -f.rate(geo, 0.0, 1.0, gravity.dot(r), local, std::pow(1.0 + u, 1.0 / 7.0));
      const Real published = -f.rate(geo, 0.0, 1.0, gravity.dot(r));
      const Real exact = compressible_column_difference(u, x);
      // A column of density rho0 about p_a (the form before): off by about
      // u/gamma of itself.
      const Real rho0_column =
          f.rho0 * (std::pow(1.0 + u, 1.0 / 7.0) - std::pow(1.0 + u - x, 1.0 / 7.0));
      // Second order in x (the third-order error measured 0.027 rho0 |x|^3).
      const Real tol = 0.05 * f.rho0 * std::abs(x * x * x);
      EXPECT_NEAR(hydro, exact, tol) << "u " << u << " dz " << dz;
      EXPECT_GT(std::abs(published - exact), 100.0 * tol) << "u " << u << " dz " << dz;
      EXPECT_GT(std::abs(rho0_column - exact), 100.0 * tol) << "u " << u << " dz " << dz;
      // The ratios to first order in u, up to the x^2 terms (0.1 |x|).
      EXPECT_NEAR(published / exact, std::pow(1.0 + u, 1.0 - 2.0 / 7.0), 0.01 * u + 0.1 * std::abs(x));
      EXPECT_NEAR(rho0_column / exact, std::pow(1.0 + u, -1.0 / 7.0), 0.01 * u + 0.1 * std::abs(x));
    }
  }
}

// Reference Fourtakas rates computed here, pair by pair, with the exact
// (un-expanded) hydrostatic term; sign = +1 for the published orientation, -1
// for a and b swapped (about_pa only with +1); about_pa: about the particle's own pressure p_a (what
// density_diffusion.h expands), else about p = 0 (as published).
std::vector<Real> reference_fourtakas(const ParticleSet<2>& ps, const SchemeOptions<2>& o,
                                      Real sign, bool about_pa = false) {
  TaitEquationOfState eos;
  eos.rho0 = o.rho0;
  eos.c0 = o.c0;
  eos.gamma = o.gamma;
  const WendlandC2<2> W(o.h);
  NeighborGrid<2> grid(2.0 * o.h);
  grid.build(ps.position);
  const Real k = o.rho0 * std::abs(o.gravity[1]) / (o.c0 * o.c0 * o.rho0 / o.gamma);
  const Real C = 2.0 * o.delta * o.h * o.c0, eta2 = 0.01 * o.h * o.h;
  std::vector<Real> out(ps.size(), 0.0);
  for (int a = 0; a < static_cast<int>(ps.size()); ++a)
    grid.for_each_neighbor(a, ps.position, [&](int b, const Vec<2>& r, Real r2) {
      const Real F = W.grad_factor(std::sqrt(r2));
      // about_pa: the compressible column through a (the density difference
      // the momentum equation holds at rest); else Fourtakas' published form.
      Real hydro;
      if (about_pa) {
        const Real level = ps.density[a] / o.rho0;
        hydro = o.rho0 * level -
                o.rho0 * std::pow(std::pow(level, o.gamma - 1.0) +
                                      (1.0 - 1.0 / o.gamma) * sign * k * r[1],
                                  1.0 / (o.gamma - 1.0));
      } else {
        hydro = -sign * o.rho0 * (std::pow(1.0 + sign * k * r[1], 1.0 / o.gamma) - 1.0);
      }
      out[a] += C * (ps.density[a] - ps.density[b] - hydro) * r2 * F / (r2 + eta2) * ps.mass[b] /
                ps.density[b];
    });
  return out;
}

struct HydroRates {
  Real max_all = 0.0, max_upper = 0.0, worst_interior_ratio = 0.0;
};

HydroRates summarise(const ParticleSet<2>& ps, const std::vector<Real>& rate, Real H) {
  HydroRates s;
  for (std::size_t a = 0; a < ps.size(); ++a) {
    const Real depth = H - ps.position[a][1];
    s.max_all = std::max(s.max_all, std::abs(rate[a]));
    if (depth < 0.5 * H) s.max_upper = std::max(s.max_upper, std::abs(rate[a]));
  }
  return s;
}

// On the hydrostatic profile, Molteni diffuses (its stencil, truncated at the
// free surface and at the bottom, sees the vertical density gradient), and
// Fourtakas should almost not. What the published form leaves is its
// linearisation of the Tait law about p = 0: (1 + p/B)^(1/gamma - 1) - 1 ~
// -(6/7) p/B at depth (4.4 % at the bottom here), nearly nothing near the top,
// and in the interior a small fraction of Molteni's curvature term. The form
// about the particle's own pressure (floatsph's) leaves almost nothing.
// (A wrong-sign second-order term once left a depth-independent -0.21
// kg/m3/s in the interior, 1.5 x Molteni's; this test caught it.)
TEST(Diffusion, FourtakasKeepsHydrostaticProfile) {
  const Real H = 0.3, c0 = 20.0, g = 9.81;
  ParticleSet<2> base = test::fluid_block<2>(Vec<2>(0.0, 0.0), Vec<2>(0.4, H), kDp);
  TaitEquationOfState eos;
  eos.c0 = c0;
  // The column the momentum equation holds at rest, grad p = rho g:
  // (rho/rho0)^(gamma-1) = 1 + (1 - 1/gamma) rho0 g depth / B (the lattice's
  // set_hydrostatic_density takes p = rho0 g depth, within 0.25 % of it here).
  for (std::size_t i = 0; i < base.size(); ++i) {
    const Real depth = H - base.position[i][1];
    base.density[i] = eos.rho0 * std::pow(1.0 + (1.0 - 1.0 / eos.gamma) * eos.rho0 * g * depth / eos.B(),
                                          1.0 / (eos.gamma - 1.0));
  }
  auto opt = diffusion_only(DiffusionType::Molteni);
  opt.c0 = c0;
  opt.gravity = Vec<2>(0.0, -g);
  ParticleSet<2> pm = base, pf = base;
  const auto dm = test::evaluate(opt, pm);
  opt.diffusion = DiffusionType::Fourtakas;
  const auto df = test::evaluate(opt, pf);
  const auto published = reference_fourtakas(base, opt, +1.0);
  const auto swapped = reference_fourtakas(base, opt, -1.0);
  const auto about_pa = reference_fourtakas(base, opt, +1.0, true);

  const HydroRates m = summarise(base, dm.density_rate, H);
  const HydroRates f = summarise(base, df.density_rate, H);
  const HydroRates p = summarise(base, published, H);
  // Interior: at least one kernel support (2h) from the top and the bottom.
  Real worst_f = 0.0, worst_p = 0.0, worst_match = 0.0, published_gap = 0.0;
  for (std::size_t a = 0; a < base.size(); ++a) {
    const Real z = base.position[a][1];
    worst_match = std::max(worst_match, std::abs(df.density_rate[a] - about_pa[a]));
    published_gap = std::max(published_gap, std::abs(about_pa[a] - published[a]));
    if (z < 2.0 * kH || z > H - 2.0 * kH) continue;
    worst_f = std::max(worst_f, std::abs(df.density_rate[a] / dm.density_rate[a]));
    worst_p = std::max(worst_p, std::abs(published[a] / dm.density_rate[a]));
  }
  const Real lin_bottom = (6.0 / 7.0) * eos.rho0 * g * H / eos.B();
  std::printf(
      "[ measured ] hydrostatic block, max |drho/dt|: Molteni %.4g, Fourtakas %.4g "
      "(ratio %.3g; (6/7) p/B at the bottom %.3g); upper half: Fourtakas/Molteni %.3g "
      "(published form %.3g); interior max |F/M| %.3g (published form %.3g)\n",
      m.max_all, f.max_all, f.max_all / m.max_all, lin_bottom, f.max_upper / m.max_upper,
      p.max_upper / m.max_upper, worst_f, worst_p);
  // The model reproduces the form about p_a pair by pair up to its expansion
  // error (measured 1.4e-4 of Molteni's largest rate, at the bottom); the
  // published form differs from it by 100 times more, so the check can fail.
  EXPECT_LT(worst_match, 2e-4 * m.max_all);
  EXPECT_GT(published_gap, 1e-2 * m.max_all);
  Real swapped_gap = 0.0;
  for (std::size_t a = 0; a < base.size(); ++a)
    swapped_gap = std::max(swapped_gap, std::abs(swapped[a] - published[a]));
  EXPECT_GT(swapped_gap, 2e-3 * m.max_all);
  // The criteria hold for the published form.
  EXPECT_LT(p.max_all, 0.06 * m.max_all);
  EXPECT_LT(p.max_upper, 1e-3 * m.max_upper);
  EXPECT_LT(worst_p, 0.25);

  EXPECT_GT(m.max_all, 1.0);  // kg/m3/s: Molteni is far from zero
  // Tighter for the compressible column about p_a: measured 8.6e-7, 8.6e-7
  // and 1.6e-6 (with rho0 g in place of rho_a g, as before: 1.4e-4, 1.2e-6
  // and 1.2e-4 on the lattice's column).
  EXPECT_LT(f.max_all, 1e-5 * m.max_all);
  EXPECT_LT(f.max_upper, 1e-5 * m.max_upper);
  EXPECT_LT(worst_f, 1e-4);
}

}  // namespace
}  // namespace floatsph
