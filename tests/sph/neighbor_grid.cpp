// The cell-linked neighbour search against brute force.
#include "sph/neighbor_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace floatsph {
namespace {

template <int Dim>
std::vector<int> brute_force(const Vec<Dim>& p, const std::vector<Vec<Dim>>& x, Real radius,
                             int skip) {
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(x.size()); ++j)
    if (j != skip && (p - x[j]).squaredNorm() < radius * radius) out.push_back(j);
  return out;
}

template <int Dim>
void expect_matches_brute_force(const std::vector<Vec<Dim>>& x, Real radius) {
  NeighborGrid<Dim> grid(radius);
  grid.build(x);
  EXPECT_EQ(grid.radius(), radius);
  // sorted_order is a permutation of 0..n-1.
  std::vector<int> order = grid.sorted_order();
  ASSERT_EQ(order.size(), x.size());
  std::sort(order.begin(), order.end());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) ASSERT_EQ(order[i], i);

  long pairs = 0;
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    std::vector<int> found;
    grid.for_each_neighbor(i, x, [&](int j, const Vec<Dim>& r, Real r2) {
      found.push_back(j);
      // r = x_i - x_j and r2 = |r|^2, exactly.
      EXPECT_EQ(r, Vec<Dim>(x[i] - x[j]));
      EXPECT_EQ(r2, r.squaredNorm());
    });
    const std::size_t visited = found.size();
    std::sort(found.begin(), found.end());
    EXPECT_EQ(std::unique(found.begin(), found.end()), found.end())
        << "duplicate neighbour of " << i;
    EXPECT_EQ(visited, found.size());
    const std::vector<int> expected = brute_force<Dim>(x[i], x, radius, i);
    ASSERT_EQ(found, expected) << "particle " << i << " at " << x[i].transpose();
    pairs += static_cast<long>(expected.size());
  }
  EXPECT_GT(pairs, static_cast<long>(x.size()));  // the test exercised real neighbourhoods
}

template <int Dim>
void expect_near_point_matches(const std::vector<Vec<Dim>>& x, Real radius,
                               const std::vector<Vec<Dim>>& probes, bool expect_some) {
  NeighborGrid<Dim> grid(radius);
  grid.build(x);
  int nonempty = 0;
  for (const auto& p : probes) {
    std::vector<int> found;
    grid.for_each_near_point(p, x, [&](int j, const Vec<Dim>& r, Real r2) {
      found.push_back(j);
      EXPECT_EQ(r, Vec<Dim>(p - x[j]));
    });
    std::sort(found.begin(), found.end());
    const std::vector<int> expected = brute_force<Dim>(p, x, radius, -1);
    ASSERT_EQ(found, expected) << "probe at " << p.transpose();
    nonempty += !expected.empty();
  }
  if (expect_some) {
    EXPECT_GT(nonempty, 0);
  }
}

template <int Dim>
std::vector<Vec<Dim>> uniform_points(int n, const Vec<Dim>& lo, const Vec<Dim>& hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  std::vector<Vec<Dim>> x(n);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) p[d] = lo[d] + (hi[d] - lo[d]) * u(rng);
  return x;
}

// Dense clusters (some points duplicated exactly) plus scattered outliers.
template <int Dim>
std::vector<Vec<Dim>> clustered_points(int n, Real radius, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<Real> g(0.0, 0.7 * radius);
  std::uniform_real_distribution<Real> u(-3.0, 2.0);
  std::vector<Vec<Dim>> centres(5);
  for (auto& c : centres)
    for (int d = 0; d < Dim; ++d) c[d] = u(rng);
  std::vector<Vec<Dim>> x;
  for (int i = 0; i < n; ++i) {
    Vec<Dim> p;
    if (i % 10 == 9) {
      for (int d = 0; d < Dim; ++d) p[d] = u(rng);  // outlier
    } else if (i % 25 == 3 && !x.empty()) {
      p = x.back();  // exact duplicate
    } else {
      p = centres[i % centres.size()];
      for (int d = 0; d < Dim; ++d) p[d] += g(rng);
    }
    x.push_back(p);
  }
  return x;
}

template <int Dim>
std::vector<Vec<Dim>> lattice_points(int per_side, Real spacing, const Vec<Dim>& origin) {
  std::vector<Vec<Dim>> x;
  const int total = static_cast<int>(std::pow(per_side, Dim));
  for (int k = 0; k < total; ++k) {
    Vec<Dim> p = origin;
    int rem = k;
    for (int d = 0; d < Dim; ++d) {
      p[d] += spacing * (rem % per_side);
      rem /= per_side;
    }
    x.push_back(p);
  }
  return x;
}

TEST(NeighborGrid, Uniform2D) {
  const auto x = uniform_points<2>(2000, Vec<2>(-0.37, -1.2), Vec<2>(0.55, -0.31), 1);
  expect_matches_brute_force<2>(x, 0.045);
}

TEST(NeighborGrid, Uniform3D) {
  const auto x = uniform_points<3>(2000, Vec<3>(-0.5, -0.2, -0.9), Vec<3>(0.3, 0.4, -0.1), 2);
  expect_matches_brute_force<3>(x, 0.09);
}

TEST(NeighborGrid, Clustered2D) {
  const Real radius = 0.03;
  expect_matches_brute_force<2>(clustered_points<2>(2000, radius, 3), radius);
}

TEST(NeighborGrid, Clustered3D) {
  const Real radius = 0.05;
  expect_matches_brute_force<3>(clustered_points<3>(2000, radius, 4), radius);
}

// Points on a lattice whose spacing divides the radius: many pairs at exactly
// the radius (excluded) and points on cell faces.
TEST(NeighborGrid, LatticeWithPairsAtTheRadius) {
  expect_matches_brute_force<2>(lattice_points<2>(40, 0.25, Vec<2>(-3.0, -7.5)), 0.5);
  expect_matches_brute_force<3>(lattice_points<3>(12, 0.25, Vec<3>(-1.0, 2.0, -0.5)), 0.5);
}

TEST(NeighborGrid, FlatAndTinySets) {
  // All points on one line (bounding box of zero height), one point, no point.
  std::vector<Vec<2>> line;
  for (int i = 0; i < 300; ++i) line.emplace_back(-1.0 + 0.013 * i, -2.0);
  expect_matches_brute_force<2>(line, 0.05);
  NeighborGrid<2> grid(0.1);
  std::vector<Vec<2>> one = {Vec<2>(0.3, -0.4)};
  grid.build(one);
  int n = 0;
  grid.for_each_neighbor(0, one, [&](int, const Vec<2>&, Real) { ++n; });
  EXPECT_EQ(n, 0);
  grid.for_each_near_point(Vec<2>(0.35, -0.4), one, [&](int, const Vec<2>&, Real) { ++n; });
  EXPECT_EQ(n, 1);
  std::vector<Vec<2>> none;
  grid.build(none);
  grid.for_each_near_point(Vec<2>(0.0, 0.0), none, [&](int, const Vec<2>&, Real) { ++n; });
  EXPECT_EQ(n, 1);
}

// A rebuilt grid forgets the previous points.
TEST(NeighborGrid, Rebuild) {
  auto a = uniform_points<2>(500, Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0), 5);
  auto b = uniform_points<2>(700, Vec<2>(-5.0, 3.0), Vec<2>(-4.0, 3.5), 6);
  NeighborGrid<2> grid(0.08);
  grid.build(a);
  grid.build(b);
  for (int i = 0; i < 700; i += 7) {
    std::vector<int> found;
    grid.for_each_neighbor(i, b, [&](int j, const Vec<2>&, Real) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, brute_force<2>(b[i], b, 0.08, i));
  }
}

template <int Dim>
std::vector<Vec<Dim>> probe_points(const Vec<Dim>& lo, const Vec<Dim>& hi, Real radius,
                                   unsigned seed) {
  // Inside, within one radius outside, and far outside the bounding box.
  std::vector<Vec<Dim>> p = uniform_points<Dim>(300, lo, hi, seed);
  const Vec<Dim> pad = Vec<Dim>::Constant(radius);
  const auto near = uniform_points<Dim>(300, lo - pad, hi + pad, seed + 1);
  for (const auto& q : near) {
    bool outside = false;
    for (int d = 0; d < Dim; ++d) outside = outside || q[d] < lo[d] || q[d] > hi[d];
    if (outside) p.push_back(q);
  }
  const Vec<Dim> big = Vec<Dim>::Constant(5.0 * radius);
  const auto far = uniform_points<Dim>(200, lo - big, hi + big, seed + 2);
  p.insert(p.end(), far.begin(), far.end());
  // Just past each corner of the box, and exactly on it.
  p.push_back(lo - Vec<Dim>::Constant(0.3 * radius));
  p.push_back(hi + Vec<Dim>::Constant(0.3 * radius));
  p.push_back(lo);
  p.push_back(hi);
  return p;
}

TEST(NeighborGrid, NearPoint2D) {
  const Vec<2> lo(-0.8, -0.3), hi(0.1, 0.6);
  const Real radius = 0.06;
  const auto x = uniform_points<2>(2000, lo, hi, 7);
  // The probes use the actual bounding box of the points.
  Vec<2> blo = x[0], bhi = x[0];
  for (const auto& p : x) blo = blo.cwiseMin(p), bhi = bhi.cwiseMax(p);
  const auto probes = probe_points<2>(blo, bhi, radius, 8);
  expect_near_point_matches<2>(x, radius, probes, true);
  // Probes just outside the box still see the particles near its edge.
  std::vector<Vec<2>> edge;
  for (int i = 0; i < 50; ++i) {
    edge.emplace_back(blo[0] - 0.5 * radius, blo[1] + (bhi[1] - blo[1]) * i / 49.0);
    edge.emplace_back(bhi[0] + 0.5 * radius, blo[1] + (bhi[1] - blo[1]) * i / 49.0);
    edge.emplace_back(blo[0] + (bhi[0] - blo[0]) * i / 49.0, bhi[1] + 0.9 * radius);
  }
  expect_near_point_matches<2>(x, radius, edge, true);
}

TEST(NeighborGrid, NearPoint3D) {
  const Vec<3> lo(-0.4, -0.6, -0.2), hi(0.2, 0.1, 0.3);
  const Real radius = 0.1;
  const auto x = uniform_points<3>(2000, lo, hi, 9);
  Vec<3> blo = x[0], bhi = x[0];
  for (const auto& p : x) blo = blo.cwiseMin(p), bhi = bhi.cwiseMax(p);
  expect_near_point_matches<3>(x, radius, probe_points<3>(blo, bhi, radius, 10), true);
  expect_near_point_matches<3>(
      clustered_points<3>(1500, radius, 11), radius,
      probe_points<3>(Vec<3>::Constant(-3.0), Vec<3>::Constant(2.0), radius, 12), false);
}

}  // namespace
}  // namespace floatsph
