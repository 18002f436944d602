// The Verlet neighbour list against brute force: its parts, its transpose,
// and its rebuild rule over runs where particles move fast.
#include "sph/neighbor_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <set>
#include <vector>

#include "sph/fluid_solver.h"
#include "sph_test_util.h"

namespace floatsph {
namespace {

template <int Dim>
struct Cloud {
  std::vector<Vec<Dim>> x;
  std::vector<ParticleKind> kind;
};

// n random points in the unit box, one in four a wall, one in eight a body particle.
template <int Dim>
Cloud<Dim> random_cloud(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  Cloud<Dim> c;
  for (int i = 0; i < n; ++i) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) p[d] = u(rng);
    c.x.push_back(p);
    const int k = i % 8;
    c.kind.push_back(k < 5 ? ParticleKind::Fluid : k < 7 ? ParticleKind::Wall : ParticleKind::Body);
  }
  return c;
}

// Every pair closer than `radius` on the positions x is in the list, in the
// part its kinds call for; a solid lists its fluid neighbours only.
template <int Dim>
long expect_covers(const NeighborList<Dim>& list, const std::vector<Vec<Dim>>& x,
                   const std::vector<ParticleKind>& kind, Real radius) {
  const int n = static_cast<int>(x.size());
  long pairs = 0;
  for (int a = 0; a < n; ++a) {
    std::set<int> fluid(list.neighbors() + list.begin(a), list.neighbors() + list.split(a));
    std::set<int> solid(list.neighbors() + list.split(a), list.neighbors() + list.end(a));
    EXPECT_EQ(fluid.size(), static_cast<std::size_t>(list.split(a) - list.begin(a)))
        << "duplicate fluid neighbour of " << a;
    EXPECT_EQ(solid.size(), static_cast<std::size_t>(list.end(a) - list.split(a)))
        << "duplicate solid neighbour of " << a;
    for (int b = 0; b < n; ++b) {
      if (b == a || (x[a] - x[b]).squaredNorm() >= radius * radius) continue;
      const bool a_fluid = kind[a] == ParticleKind::Fluid, b_fluid = kind[b] == ParticleKind::Fluid;
      if (!a_fluid && !b_fluid) continue;  // solid-solid pairs are never needed
      ++pairs;
      if (b_fluid)
        EXPECT_TRUE(fluid.count(b)) << "pair " << a << "-" << b << " missing";
      else
        EXPECT_TRUE(solid.count(b)) << "pair " << a << "-" << b << " missing";
    }
    for (int b : fluid) EXPECT_EQ(kind[b], ParticleKind::Fluid);
    for (int b : solid) EXPECT_NE(kind[b], ParticleKind::Fluid);
    if (kind[a] != ParticleKind::Fluid) EXPECT_TRUE(solid.empty());
  }
  return pairs;
}

template <int Dim>
void expect_list_matches_brute_force(int n, Real radius, Real skin) {
  const Cloud<Dim> c = random_cloud<Dim>(n, 7);
  NeighborList<Dim> list;
  list.build(c.x, c.kind, radius, skin);
  EXPECT_EQ(list.stale(c.x), skin == 0.0);  // a zero skin is rebuilt at every evaluation
  // Exactly the pairs within radius + skin: the coverage at that radius, and no more.
  const long pairs = expect_covers(list, c.x, c.kind, radius + skin);
  long listed = 0;
  for (int a = 0; a < n; ++a) {
    for (auto k = list.begin(a); k < list.end(a); ++k) {
      const int b = list.neighbors()[k];
      EXPECT_LT((c.x[a] - c.x[b]).norm(), radius + skin);
      // The pair is listed from both sides.
      const int* from_b = list.neighbors() + list.begin(b);
      EXPECT_NE(std::find(from_b, list.neighbors() + list.end(b), a),
                list.neighbors() + list.end(b));
      ++listed;
    }
  }
  EXPECT_EQ(listed, pairs);
  EXPECT_GT(pairs, 10L * n);
  // The upper halves: every fluid-fluid pair exactly once, from its lower
  // particle, and no partner farther than upper_span() above it.
  long once = 0, fluid_pairs = 0;
  int span = 0;
  for (int a = 0; a < n; ++a) {
    if (c.kind[a] != ParticleKind::Fluid) {
      EXPECT_EQ(list.upper(a), list.split(a));
      continue;
    }
    EXPECT_GE(list.upper(a), list.begin(a));
    EXPECT_LE(list.upper(a), list.split(a));
    for (auto k = list.begin(a); k < list.split(a); ++k) {
      const int b = list.neighbors()[k];
      ++fluid_pairs;
      EXPECT_EQ(b > a, k >= list.upper(a)) << "pair " << a << "-" << b << " in the wrong half";
      if (b > a) ++once, span = std::max(span, b - a);
    }
  }
  EXPECT_EQ(2 * once, fluid_pairs);
  EXPECT_EQ(list.upper_span(), span);
  EXPECT_GT(span, 0);
}

TEST(NeighborList, EqualsBruteForce2d) {
  expect_list_matches_brute_force<2>(2000, 0.05, 0.01);
}
TEST(NeighborList, EqualsBruteForce3d) {
  expect_list_matches_brute_force<3>(3000, 0.12, 0.02);
}
TEST(NeighborList, ZeroSkinEqualsBruteForce) {
  expect_list_matches_brute_force<2>(1000, 0.08, 0.0);
}

// The rebuild rule: positions moved by random walks of very different
// speeds; the list is rebuilt only when stale() says so, and after every
// move no pair within the radius is missing.
TEST(NeighborList, RebuildRuleNeverMissesAPair) {
  Cloud<2> c = random_cloud<2>(1500, 11);
  const Real radius = 0.05, skin = 0.01;
  std::mt19937_64 rng(3);
  std::normal_distribution<Real> step(0.0, 1.0);
  NeighborList<2> list;
  list.build(c.x, c.kind, radius, skin);
  int builds = 1, moves = 200;
  for (int m = 0; m < moves; ++m) {
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      // Most particles creep; one in fifty moves ten times faster.
      const Real s = (i % 50 == 0 ? 0.06 : 0.006) * skin;
      for (int d = 0; d < 2; ++d) c.x[i][d] += s * step(rng);
    }
    if (list.stale(c.x)) {
      list.build(c.x, c.kind, radius, skin);
      ++builds;
    }
    expect_covers(list, c.x, c.kind, radius);
    if (testing::Test::HasFailure()) FAIL() << "after move " << m;
  }
  // The list was reused (the fast particles need a rebuild every few moves).
  EXPECT_GT(builds, 10);
  EXPECT_LT(builds, moves / 2);
}

// A stale() that the largest displacement decides: just below half the skin
// the list holds, at half the skin it is stale.
// Row ranges (particles sorted by the list's own cells first): every pair
// (a fluid, b > a) within the radius after moves of up to 0.49 of the half
// skin lies in exactly one of a's ranges, and every range lies above a and
// within row_span(); unsorted particles get none.
template <int Dim>
void expect_row_ranges_cover(int n, unsigned seed) {
  Cloud<Dim> c = random_cloud<Dim>(n, seed);
  const Real radius = 0.06, skin = 0.012;
  NeighborList<Dim> list;
  list.build(c.x, c.kind, radius, skin);
  EXPECT_FALSE(list.has_row_ranges()) << "random order";
  const std::vector<int> order = list.sort_order(c.x, radius, skin);
  Cloud<Dim> s;
  for (int i : order) s.x.push_back(c.x[i]), s.kind.push_back(c.kind[i]);
  list.build(s.x, s.kind, radius, skin);
  ASSERT_TRUE(list.has_row_ranges());
  std::mt19937_64 rng(seed + 7);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (auto& p : s.x) {
    Vec<Dim> dx;
    for (int d = 0; d < Dim; ++d) dx[d] = u(rng);
    p += 0.49 * 0.5 * skin * dx.normalized();
  }
  ASSERT_FALSE(list.stale(s.x));
  constexpr int kRows = NeighborList<Dim>::kRowsPerParticle;
  long pairs = 0, tested = 0;
  for (int a = 0; a < n; ++a) {
    if (s.kind[a] != ParticleKind::Fluid) continue;
    const int* r = list.row_ranges() + static_cast<std::size_t>(a) * 2 * kRows;
    std::vector<int> hits(n, 0);
    for (int k = 0; k < kRows; ++k) {
      ASSERT_LE(r[2 * k], r[2 * k + 1]);
      if (r[2 * k] == r[2 * k + 1]) continue;
      EXPECT_GT(r[2 * k], a);
      EXPECT_LE(r[2 * k + 1] - 1 - a, list.row_span());
      for (int b = r[2 * k]; b < r[2 * k + 1]; ++b) ++hits[b], ++tested;
    }
    for (int b = a + 1; b < n; ++b) {
      EXPECT_LE(hits[b], 1) << "pair " << a << "-" << b << " in two ranges";
      if ((s.x[a] - s.x[b]).squaredNorm() >= radius * radius) continue;
      ++pairs;
      EXPECT_EQ(hits[b], 1) << "pair " << a << "-" << b << " missing from the rows";
    }
  }
  EXPECT_GT(pairs, 10 * n / 8);
  std::printf("[ measured ] %dD: %ld pairs within the radius, %ld tested by the rows (%.1f%%)\n",
              Dim, pairs, tested, 100.0 * pairs / tested);
}

TEST(NeighborList, RowRangesHoldEveryUpperPair2d) { expect_row_ranges_cover<2>(3000, 21); }
TEST(NeighborList, RowRangesHoldEveryUpperPair3d) { expect_row_ranges_cover<3>(6000, 22); }

TEST(NeighborList, StaleAtHalfTheSkin) {
  Cloud<2> c = random_cloud<2>(200, 5);
  NeighborList<2> list;
  list.build(c.x, c.kind, 0.05, 0.01);
  c.x[17][0] += 0.00499;
  EXPECT_FALSE(list.stale(c.x));
  c.x[17][0] += 0.00002;
  EXPECT_TRUE(list.stale(c.x));
  c.x.pop_back();
  EXPECT_TRUE(list.stale(c.x));  // another particle count
}

// A violent run (a block thrown at 20 m/s against a wall): after every step,
// while the solver's list is not stale it covers every pair within 2h, and
// the list was rebuilt far less often than once per step.
TEST(NeighborList, SolverRunNeverMissesAPair) {
  SchemeOptions<2> o;
  o.dp = 0.02;
  o.h = 1.5 * o.dp;
  o.c0 = 60.0;
  o.gravity = Vec<2>(0.0, -9.81);
  o.boundary = BoundaryType::Adami;
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>(0.1, 0.1), Vec<2>(0.5, 0.5), o.dp);
  for (auto& v : ps.velocity) v = Vec<2>(20.0, 5.0);
  for (Real x = -0.06; x <= 1.2; x += o.dp)
    for (int l = 0; l < 3; ++l) {
      ps.add(Vec<2>(x, -l * o.dp), Vec<2>::Zero(), 1000.0, 0.4, ParticleKind::Wall);
      ps.add(Vec<2>(1.0 + l * o.dp, x), Vec<2>::Zero(), 1000.0, 0.4, ParticleKind::Wall);
    }
  FluidSolver<2> solver(o, std::move(ps));
  const int steps = 150;
  int checked = 0;
  for (int s = 0; s < steps; ++s) {
    solver.step(1.0);
    const auto& p = solver.particles();
    if (solver.neighbor_list().stale(p.position)) continue;
    expect_covers(solver.neighbor_list(), p.position, p.kind, 2.0 * o.h);
    ++checked;
    if (testing::Test::HasFailure()) FAIL() << "after step " << s;
  }
  EXPECT_GT(checked, steps / 2);
  EXPECT_LT(solver.list_builds(), steps);
  EXPECT_GT(solver.list_builds(), 3);
}

}  // namespace
}  // namespace floatsph
