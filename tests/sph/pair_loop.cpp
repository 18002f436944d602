// The pair loop that evaluates each fluid-fluid pair once (sph/fluid_forces.h)
// against a brute-force gather of the same formulas over all particles, and
// its results for different thread counts, bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "sph/kernels.h"
#include "sph/neighbor_list.h"
#include "sph/simd_dispatch.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

// A jittered block of fluid with random masses, densities and velocities, a
// two-layer DBC wall below it and a row of body particles inside it.
template <int Dim>
ParticleSet<Dim> mixed_cloud(int per_side, Real dp, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  ParticleSet<Dim> ps;
  const int layers = Dim == 2 ? per_side : per_side / 2;
  auto jitter = [&]() {
    Vec<Dim> j;
    for (int d = 0; d < Dim; ++d) j[d] = 0.2 * dp * u(rng);
    return j;
  };
  auto random_v = [&]() {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = 0.5 * u(rng);
    return v;
  };
  const Real m0 = 1000.0 * std::pow(dp, Dim);
  for (int k = -2; k < layers; ++k) {
    for (int i = 0; i < per_side; ++i) {
      for (int j = 0; j < (Dim == 3 ? per_side : 1); ++j) {
        Vec<Dim> x;
        x[0] = i * dp;
        if constexpr (Dim == 3) x[1] = j * dp;
        x[Dim - 1] = k * dp;
        const bool wall = k < 0;
        const bool body = k == layers / 2 && i > per_side / 4 && i < per_side / 2;
        const ParticleKind kind =
            wall ? ParticleKind::Wall : (body ? ParticleKind::Body : ParticleKind::Fluid);
        if (!wall) x += jitter();
        const Real rho = 1000.0 * (1.0 + 0.01 * u(rng));
        ps.add(x, wall ? Vec<Dim>::Zero() : random_v(), rho, m0 * (1.0 + 0.1 * u(rng)), kind,
               body ? 0 : -1);
      }
    }
  }
  // Shuffled, so that list order and index order are unrelated.
  std::vector<int> order(ps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), rng);
  ps.permute(order);
  return ps;
}

template <int Dim>
SchemeOptions<Dim> pair_options(DiffusionType diffusion, bool xsph, bool tensile) {
  SchemeOptions<Dim> o;
  o.kernel = KernelType::WendlandC2;
  o.viscosity = ViscosityType::Artificial;
  o.diffusion = diffusion;
  o.boundary = BoundaryType::Dbc;
  o.dp = 0.01;
  o.h = 1.5 * o.dp;
  o.c0 = 20.0;
  o.alpha = 0.05;
  o.delta = 0.1;
  o.boundary_viscosity_factor = 0.5;
  o.xsph = xsph;
  o.tensile_correction = tensile;
  o.gravity = Vec<Dim>::Zero();
  o.gravity[Dim - 1] = -9.81;
  return o;
}

// The right-hand side of sph/fluid_forces.h's header, gathered for every
// particle from every other particle within 2h, in double.
template <int Dim>
Derivatives<Dim> brute_force(const SchemeOptions<Dim>& o, const ParticleSet<Dim>& ps) {
  const WendlandC2<Dim> kernel(o.h);
  const int n = static_cast<int>(ps.size());
  const Real B = o.c0 * o.c0 * o.rho0 / o.gamma, eta2 = 0.01 * o.h * o.h;
  const Real coeff = 2.0 * o.delta * o.h * o.c0, w_dp = kernel.W(o.dp);
  std::vector<Real> p(n);
  for (int i = 0; i < n; ++i) p[i] = B * (std::pow(ps.density[i] / o.rho0, o.gamma) - 1.0);
  Derivatives<Dim> d;
  d.resize(n, o.xsph);
  for (int a = 0; a < n; ++a) {
    const bool fluid_a = ps.kind[a] == ParticleKind::Fluid;
    Vec<Dim> acc = Vec<Dim>::Zero(), xs = Vec<Dim>::Zero();
    Real drho = 0.0;
    for (int b = 0; b < n; ++b) {
      const bool fluid_b = ps.kind[b] == ParticleKind::Fluid;
      if (b == a || (!fluid_a && !fluid_b)) continue;
      const Vec<Dim> r = ps.position[a] - ps.position[b];
      const Real rr = r.norm();
      if (rr >= 2.0 * o.h) continue;
      const Vec<Dim> v = ps.velocity[a] - ps.velocity[b];
      const Real F = kernel.grad_factor(rr), vr = v.dot(r), mb = ps.mass[b];
      const Real rho_a = ps.density[a], rho_b = ps.density[b];
      const Real scale = fluid_a && fluid_b ? 1.0 : o.boundary_viscosity_factor;
      // Monaghan (1992) artificial viscosity.
      const Real pi =
          vr < 0.0 ? -2.0 * o.alpha * o.c0 * o.h * vr / ((rr * rr + eta2) * (rho_a + rho_b)) : 0.0;
      Real pterm = p[a] / (rho_a * rho_a) + p[b] / (rho_b * rho_b) + scale * pi;
      if (o.tensile_correction) {
        // Monaghan (2000): R = eps |p| / rho^2 where p < 0.
        auto R = [&](int i) {
          const Real pr2 = p[i] / (ps.density[i] * ps.density[i]);
          return pr2 < 0.0 ? -o.tensile_epsilon * pr2 : 0.0;
        };
        pterm += (R(a) + R(b)) * std::pow(kernel.W(rr) / w_dp, 4);
      }
      acc -= mb * pterm * F * r;
      drho += mb * vr * F;
      if (fluid_a && fluid_b) {
        Real rho_ab = rho_a - rho_b;
        if (o.diffusion == DiffusionType::Fourtakas) {
          // Fourtakas et al. (2019): minus the hydrostatic difference, to second
          // order, of the compressible column through a (grad p = rho g):
          // x' = x level B / (B + p_a), level = (1 + p_a/B)^(1/gamma).
          const Real level = std::pow(1.0 + p[a] / B, 1.0 / o.gamma);
          const Real x = o.rho0 / B * o.gravity.dot(r) * B / (B + p[a]) * level;
          rho_ab -= o.rho0 / o.gamma * level * x * (1.0 - (1.0 / o.gamma - 0.5) * x);
        }
        if (o.diffusion != DiffusionType::None)
          drho += coeff * rho_ab * rr * rr * F / (rr * rr + eta2) * mb / rho_b;
        if (o.xsph) xs -= 2.0 * mb / (rho_a + rho_b) * kernel.W(rr) * v;
      }
    }
    if (fluid_a) {
      d.acceleration[a] = acc + o.gravity;
      d.density_rate[a] = drho;
      if (o.xsph) d.xsph[a] = o.xsph_epsilon * xs;
    } else {
      d.density_rate[a] = drho;
      if (ps.kind[a] == ParticleKind::Body) d.boundary_force[a] = ps.mass[a] * acc;
    }
  }
  return d;
}

template <int Dim>
Derivatives<Dim> listed(const SchemeOptions<Dim>& o, ParticleSet<Dim>& ps, Real skin) {
  auto model = make_force_model(o);
  NeighborGrid<Dim> grid(2.0 * o.h);
  grid.build(ps.position);
  NeighborList<Dim> list;
  list.build(ps.position, ps.kind, 2.0 * o.h, skin);
  Derivatives<Dim> d;
  model->compute(ps, grid, list, SurfaceSamples<Dim>{}, d);
  return d;
}

template <int Dim>
Real largest(const std::vector<Vec<Dim>>& v) {
  Real m = 0.0;
  for (const auto& x : v) m = std::max(m, x.norm());
  return m;
}

template <int Dim>
void expect_matches_brute_force(DiffusionType diffusion, bool xsph, bool tensile) {
  const auto o = pair_options<Dim>(diffusion, xsph, tensile);
  ParticleSet<Dim> ps = mixed_cloud<Dim>(Dim == 2 ? 24 : 10, o.dp, 5);
  const Derivatives<Dim> ref = brute_force(o, ps);
  const Derivatives<Dim> got = listed(o, ps, 0.2 * o.h);
  const int n = static_cast<int>(ps.size());
  const Real acc_scale = largest<Dim>(ref.acceleration);
  const Real force_scale = largest<Dim>(ref.boundary_force);
  Real drho_scale = 0.0, xsph_scale = 0.0;
  for (int i = 0; i < n; ++i) drho_scale = std::max(drho_scale, std::abs(ref.density_rate[i]));
  if (xsph) xsph_scale = largest<Dim>(ref.xsph);
  Real e_acc = 0.0, e_drho = 0.0, e_force = 0.0, e_xsph = 0.0;
  for (int i = 0; i < n; ++i) {
    e_acc = std::max(e_acc, (got.acceleration[i] - ref.acceleration[i]).norm());
    e_drho = std::max(e_drho, std::abs(got.density_rate[i] - ref.density_rate[i]));
    e_force = std::max(e_force, (got.boundary_force[i] - ref.boundary_force[i]).norm());
    if (xsph) e_xsph = std::max(e_xsph, (got.xsph[i] - ref.xsph[i]).norm());
  }
  std::printf(
      "[ measured ] %dD, %zu particles: largest difference from brute force, relative: "
      "acceleration %.2e, density rate %.2e, body force %.2e, xsph %.2e\n",
      Dim, ps.size(), e_acc / acc_scale, e_drho / drho_scale, e_force / force_scale,
      xsph ? e_xsph / xsph_scale : 0.0);
  // The cloud makes every term matter: accelerations well above gravity.
  EXPECT_GT(acc_scale, 10.0);
  EXPECT_GT(force_scale, 0.0);
  EXPECT_LT(e_acc, 1e-11 * acc_scale);
  EXPECT_LT(e_drho, 1e-11 * drho_scale);
  EXPECT_LT(e_force, 1e-11 * force_scale);
  if (xsph) EXPECT_LT(e_xsph, 1e-11 * xsph_scale);
}

TEST(PairLoop, EachPairOnceEqualsBruteForce2D) {
  expect_matches_brute_force<2>(DiffusionType::Fourtakas, false, false);
  expect_matches_brute_force<2>(DiffusionType::Molteni, true, true);
}
TEST(PairLoop, EachPairOnceEqualsBruteForce3D) {
  expect_matches_brute_force<3>(DiffusionType::Fourtakas, false, false);
  expect_matches_brute_force<3>(DiffusionType::Molteni, true, true);
}

// Enough particles for many blocks of the two-phase loop: every thread count
// gives the same bits.
template <int Dim>
void expect_same_for_any_thread_count() {
  const auto o = pair_options<Dim>(DiffusionType::Fourtakas, true, true);
  ParticleSet<Dim> ps = mixed_cloud<Dim>(Dim == 2 ? 90 : 26, o.dp, 9);
  // Sorted by cell as the solver keeps them, so the blocks are many.
  NeighborGrid<Dim> grid(2.2 * o.h);
  grid.build(ps.position);
  ps.permute(grid.sorted_order());
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Derivatives<Dim> one = listed(o, ps, 0.2 * o.h);
  for (int threads : {2, 3}) {
    omp_set_num_threads(threads);
    const Derivatives<Dim> many = listed(o, ps, 0.2 * o.h);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ASSERT_EQ(many.acceleration[i], one.acceleration[i]) << threads << " threads, particle " << i;
      ASSERT_EQ(many.density_rate[i], one.density_rate[i]) << threads << " threads, particle " << i;
      ASSERT_EQ(many.xsph[i], one.xsph[i]) << threads << " threads, particle " << i;
      ASSERT_EQ(many.boundary_force[i], one.boundary_force[i]) << threads << " threads";
    }
    EXPECT_EQ(many.max_mu, one.max_mu);
    EXPECT_EQ(many.max_acceleration, one.max_acceleration);
  }
  omp_set_num_threads(before);
  EXPECT_GT(ps.size(), 8000u);
}

TEST(PairLoop, SameBitsForAnyThreadCount2D) {
  expect_same_for_any_thread_count<2>();
}
TEST(PairLoop, SameBitsForAnyThreadCount3D) {
  expect_same_for_any_thread_count<3>();
}

// The row loop (single precision, particles in the list's cell order, the
// fluid-fluid pairs read from the rows of cells; sph/fluid_forces.h) for
// every instruction set this CPU has: against the brute-force gather in
// double and against the list loop in float, on a list built before the
// particles moved by up to 0.45 of the half skin (so every pair that comes
// within the support after the build must still be found).
template <int Dim>
struct RowCase {
  SchemeOptions<Dim> o;
  ParticleSet<Dim> ps;
  NeighborList<Dim> list;
};

template <int Dim>
RowCase<Dim> row_case(int per_side, unsigned seed) {
  RowCase<Dim> c{pair_options<Dim>(DiffusionType::Fourtakas, false, false),
                 mixed_cloud<Dim>(per_side, 0.01, seed), {}};
  c.o.precision = Precision::Single;
  const Real skin = 0.2 * c.o.h;
  c.ps.permute(c.list.sort_order(c.ps.position, 2.0 * c.o.h, skin));
  c.list.build(c.ps.position, c.ps.kind, 2.0 * c.o.h, skin);
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (std::size_t i = 0; i < c.ps.size(); ++i) {
    Vec<Dim> dx;
    for (int d = 0; d < Dim; ++d) dx[d] = u(rng);
    c.ps.position[i] += 0.45 * 0.5 * skin * dx.normalized();
  }
  EXPECT_FALSE(c.list.stale(c.ps.position));
  EXPECT_TRUE(c.list.has_row_ranges());
  return c;
}

template <int Dim>
Derivatives<Dim> on_list(const SchemeOptions<Dim>& o, ParticleSet<Dim>& ps,
                         const NeighborList<Dim>& list, bool* used_rows = nullptr) {
  auto model = make_force_model(o);
  if (used_rows) *used_rows = model->uses_row_ranges();
  NeighborGrid<Dim> grid(2.0 * o.h);
  grid.build(ps.position);
  Derivatives<Dim> d;
  model->compute(ps, grid, list, SurfaceSamples<Dim>{}, d);
  return d;
}

struct Relative {
  double acc = 0.0, drho = 0.0, force = 0.0;
};
template <int Dim>
Relative difference(const Derivatives<Dim>& got, const Derivatives<Dim>& ref) {
  const std::size_t n = ref.acceleration.size();
  Real acc_scale = largest<Dim>(ref.acceleration), force_scale = largest<Dim>(ref.boundary_force);
  Real drho_scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) drho_scale = std::max(drho_scale, std::abs(ref.density_rate[i]));
  Relative e;
  for (std::size_t i = 0; i < n; ++i) {
    e.acc = std::max(e.acc, (got.acceleration[i] - ref.acceleration[i]).norm() / acc_scale);
    e.drho = std::max(e.drho, std::abs(got.density_rate[i] - ref.density_rate[i]) / drho_scale);
    e.force = std::max(e.force, (got.boundary_force[i] - ref.boundary_force[i]).norm() / force_scale);
  }
  return e;
}

// The instruction sets to try: the generic one with the row loop switched on
// (it runs the list loop otherwise), and each vector set this CPU has.
std::vector<PairLoopIsa> row_loop_sets() {
  std::vector<PairLoopIsa> sets{PairLoopIsa::Generic};
  if (best_pair_loop_isa() >= PairLoopIsa::Avx2) sets.push_back(PairLoopIsa::Avx2);
  if (best_pair_loop_isa() >= PairLoopIsa::Avx512) sets.push_back(PairLoopIsa::Avx512);
  return sets;
}

template <int Dim>
void expect_row_loop_matches() {
  RowCase<Dim> c = row_case<Dim>(Dim == 2 ? 24 : 10, 5);
  const Derivatives<Dim> ref = brute_force(c.o, c.ps);
  const PairLoopIsa before = pair_loop_isa();
  // The list loop in float: what single precision costs, the yardstick.
  set_pair_loop_isa(PairLoopIsa::Generic);
  set_pair_loop_generic_rows(false);
  bool rows = true;
  const Relative list_error = difference<Dim>(on_list(c.o, c.ps, c.list, &rows), ref);
  EXPECT_FALSE(rows);
  for (PairLoopIsa isa : row_loop_sets()) {
    set_pair_loop_isa(isa);
    set_pair_loop_generic_rows(true);
    const Derivatives<Dim> got = on_list(c.o, c.ps, c.list, &rows);
    EXPECT_TRUE(rows) << pair_loop_isa_name(isa);
    const Relative e = difference<Dim>(got, ref);
    std::printf(
        "[ measured ] %dD row loop (%s), %zu particles: largest difference from brute force, "
        "relative: acceleration %.2e, density rate %.2e, body force %.2e (the list loop in "
        "float: %.2e, %.2e, %.2e)\n",
        Dim, pair_loop_isa_name(isa), c.ps.size(), e.acc, e.drho, e.force, list_error.acc,
        list_error.drho, list_error.force);
    // Float rounding, no missed or doubled pair (one pair is ~1e-2 of the scale).
    EXPECT_LT(e.acc, 1e-5) << pair_loop_isa_name(isa);
    EXPECT_LT(e.drho, 1e-5) << pair_loop_isa_name(isa);
    EXPECT_LT(e.force, 1e-5) << pair_loop_isa_name(isa);
    EXPECT_LT(e.acc, 4.0 * list_error.acc + 1e-7) << pair_loop_isa_name(isa);
  }
  set_pair_loop_isa(before);
  set_pair_loop_generic_rows(false);
}

TEST(PairLoop, RowLoopEqualsBruteForce2D) { expect_row_loop_matches<2>(); }
TEST(PairLoop, RowLoopEqualsBruteForce3D) { expect_row_loop_matches<3>(); }

template <int Dim>
void expect_row_loop_same_bits() {
  RowCase<Dim> c = row_case<Dim>(Dim == 2 ? 90 : 26, 9);
  const int before = omp_get_max_threads();
  const PairLoopIsa isa_before = pair_loop_isa();
  for (PairLoopIsa isa : row_loop_sets()) {
    set_pair_loop_isa(isa);
    set_pair_loop_generic_rows(true);
    omp_set_num_threads(1);
    const Derivatives<Dim> one = on_list(c.o, c.ps, c.list);
    for (int threads : {2, 3}) {
      omp_set_num_threads(threads);
      const Derivatives<Dim> many = on_list(c.o, c.ps, c.list);
      for (std::size_t i = 0; i < c.ps.size(); ++i) {
        ASSERT_EQ(many.acceleration[i], one.acceleration[i]) << threads << " threads, " << i;
        ASSERT_EQ(many.density_rate[i], one.density_rate[i]) << threads << " threads, " << i;
        ASSERT_EQ(many.boundary_force[i], one.boundary_force[i]) << threads << " threads";
      }
      EXPECT_EQ(many.max_mu, one.max_mu);
    }
  }
  omp_set_num_threads(before);
  set_pair_loop_isa(isa_before);
  set_pair_loop_generic_rows(false);
  EXPECT_GT(c.ps.size(), 8000u);
}

TEST(PairLoop, RowLoopSameBitsForAnyThreadCount2D) { expect_row_loop_same_bits<2>(); }
TEST(PairLoop, RowLoopSameBitsForAnyThreadCount3D) { expect_row_loop_same_bits<3>(); }

}  // namespace
}  // namespace floatsph
