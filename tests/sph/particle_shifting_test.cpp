// Particle shifting (sph/particle_shifting.h): it evens out a disordered
// distribution inside the fluid, leaves a regular lattice and a free surface
// where they are, and does nothing to fluid at rest.
#include "sph/particle_shifting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sph/kernels.h"
#include "sph/list_neighbors.h"
#include "sph/neighbor_list.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

constexpr Real kDp = 0.01;
constexpr Real kH = 1.5 * kDp;

// grad C_a = sum_b (m_b / rho_b) grad_a W_ab with the particles at x (the
// grid built on x).
Vec<2> concentration_gradient(const ParticleSet<2>& ps, const std::vector<Vec<2>>& x,
                              const NeighborGrid<2>& grid, int a) {
  const WendlandC2<2> kernel(kH);
  Vec<2> g = Vec<2>::Zero();
  grid.for_each_neighbor(a, x, [&](int b, const Vec<2>& r, Real r2) {
    if (r2 > 0.0) g += (ps.mass[b] / ps.density[b] * kernel.grad_factor(std::sqrt(r2))) * r;
  });
  return g;
}

// RMS of |grad C| h over the particles at least 3 h inside the block
// [0, side]^2: zero on a perfect lattice.
Real interior_concentration_gradient(const ParticleSet<2>& ps, Real side) {
  NeighborGrid<2> grid(2.0 * kH);
  grid.build(ps.position);
  Real sum = 0.0;
  int count = 0;
  for (int a = 0; a < static_cast<int>(ps.size()); ++a) {
    const Vec<2>& x = ps.position[a];
    if (x.minCoeff() < 3 * kH || x.maxCoeff() > side - 3 * kH) continue;
    const Vec<2> g = concentration_gradient(ps, ps.position, grid, a);
    sum += (g * kH).squaredNorm();
    ++count;
  }
  return std::sqrt(sum / count);
}

int shift_once(ParticleSet<2>& ps, Real dt, Real surface_threshold = 1.5) {
  NeighborGrid<2> grid(2.0 * kH);
  grid.build(ps.position);
  ShiftingSettings s;
  s.surface_threshold = surface_threshold;
  return apply_particle_shifting(ps, grid, WendlandC2<2>(kH), kH, kDp, dt, s);
}

// A square block of fluid on the lattice, each particle moved by up to 0.15 dp.
ParticleSet<2> disordered_block(Real side, unsigned seed) {
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>::Zero(), Vec<2>(side, side), kDp);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (auto& x : ps.position) x += 0.15 * kDp * Vec<2>(u(rng), u(rng));
  return ps;
}

TEST(ParticleShifting, EvensOutADisorderedInterior) {
  const Real side = 0.4;
  ParticleSet<2> ps = disordered_block(side, 3);
  for (auto& v : ps.velocity) v = Vec<2>(1.0, 0.0);
  const Real before = interior_concentration_gradient(ps, side);
  const Real dt = 0.05 * kH;  // D = A h |v| dt = 0.1 h^2 per pass
  for (int pass = 0; pass < 20; ++pass) shift_once(ps, dt);
  const Real after = interior_concentration_gradient(ps, side);
  std::printf("[ measured ] RMS |grad C| h inside: %.4f before, %.4f after 20 passes\n", before,
              after);
  EXPECT_GT(before, 0.05);  // the disorder is visible in grad C
  EXPECT_LT(after, 0.5 * before);
}

TEST(ParticleShifting, KeepsALatticeAndItsFreeSurfaceInPlace) {
  const Real side = 0.2;
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>::Zero(), Vec<2>(side, side), kDp);
  for (auto& v : ps.velocity) v = Vec<2>(1.0, 0.0);
  const std::vector<Vec<2>> x0 = ps.position;
  const int surface = shift_once(ps, 0.05 * kH);
  // Away from the corners (where the surface normal turns) nothing moves.
  Real moved = 0.0, moved_corner = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Real d = (ps.position[i] - x0[i]).norm();
    const Vec<2> c = x0[i].cwiseMin(Vec<2>::Constant(side) - x0[i]);  // distance to the sides
    if (c.maxCoeff() < 2 * kH)
      moved_corner = std::max(moved_corner, d);
    else
      moved = std::max(moved, d);
  }
  // The four sides of the block are free surfaces: at least their outer rows.
  const int per_side = static_cast<int>(std::lround(side / kDp));
  std::printf(
      "[ measured ] lattice: %d surface particles of %zu, largest shift %.3e dp "
      "(%.3e dp in the corners)\n",
      surface, ps.size(), moved / kDp, moved_corner / kDp);
  EXPECT_GE(surface, 4 * per_side - 4);
  EXPECT_LT(surface, static_cast<int>(ps.size()) / 2);
  EXPECT_LT(moved, 1e-9 * kDp);
  // In the corners the nearest surface particle's normal is off by up to 45
  // degrees: measured 1.5e-2 dp at this D (0.1 h^2, 2.5 times a real step's).
  EXPECT_LT(moved_corner, 0.02 * kDp);

  // Without the surface treatment the outer rows are pushed outwards.
  ParticleSet<2> raw = test::fluid_block<2>(Vec<2>::Zero(), Vec<2>(side, side), kDp);
  for (auto& v : raw.velocity) v = Vec<2>(1.0, 0.0);
  shift_once(raw, 0.05 * kH, 0.0);
  Real top_rise = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (x0[i].y() > side - kDp) top_rise = std::max(top_rise, raw.position[i].y() - x0[i].y());
  EXPECT_GT(top_rise, 1e-3 * kDp);
}

// A body shell of three rings (R = 8.5 dp, as the 0.11 m cylinder at the
// study dp) in lattice fluid moving past it at 2 m/s. Beside the curved
// shell grad C is not zero; the shift there keeps only its part along the
// shell, so the fluid is neither drawn into the body nor pushed off it.
TEST(ParticleShifting, BesideACurvedShellTheFluidShiftsOnlyAlongIt) {
  const Real R = 8.5 * kDp, rho = 1000.0;
  ParticleSet<2> ps;
  for (int ring = 0; ring < 3; ++ring) {
    const Real r = R - ring * kDp;
    const int count = static_cast<int>(std::lround(2 * 3.14159265358979 * r / kDp));
    for (int k = 0; k < count; ++k) {
      const Real th = 2 * 3.14159265358979 * k / count;
      ps.add(Vec<2>(r * std::cos(th), r * std::sin(th)), Vec<2>(0.0, -2.0), rho, rho * kDp * kDp,
             ParticleKind::Body, 0);
    }
  }
  const Real side = R + 8 * kDp, speed = 2.0;
  ParticleSet<2> fluid = test::fluid_block<2>(Vec<2>::Constant(-side), Vec<2>::Constant(side), kDp);
  for (std::size_t i = 0; i < fluid.size(); ++i)
    if (fluid.position[i].norm() >= R + 0.5 * kDp)
      ps.add(fluid.position[i], Vec<2>(0.0, -speed), rho, fluid.mass[i], ParticleKind::Fluid);
  const std::vector<Vec<2>> x0 = ps.position;
  const Real dt = 0.2 * kH / 40.0;  // a step at c0 = 40 m/s
  NeighborGrid<2> grid(2.0 * kH);
  grid.build(ps.position);
  const Real D = ShiftingSettings{}.coefficient * kH * speed * dt;  // D = A h |v| dt
  Real radial_raw = 0.0, radial = 0.0, tangential = 0.0;
  int beside = 0;
  shift_once(ps, dt);
  for (int a = 0; a < static_cast<int>(ps.size()); ++a) {
    if (ps.kind[a] != ParticleKind::Fluid || x0[a].norm() > R + 2 * kDp) continue;
    // The shift the concentration gradient asks for, before the projection.
    const Vec<2> raw = -D * concentration_gradient(ps, x0, grid, a);
    const Vec<2> n = x0[a].normalized(), t(-n.y(), n.x());
    const Vec<2> d = ps.position[a] - x0[a];
    radial_raw = std::max(radial_raw, std::abs(raw.dot(n)));
    radial = std::max(radial, std::abs(d.dot(n)));
    tangential = std::max(tangential, std::abs(d.dot(t)));
    ++beside;
  }
  std::printf(
      "[ measured ] beside the shell (%d particles): largest radial shift %.2e dp (unprojected "
      "%.2e dp), tangential %.2e dp\n",
      beside, radial / kDp, radial_raw / kDp, tangential / kDp);
  ASSERT_GT(beside, 50);
  EXPECT_GT(radial_raw, 1e-4 * kDp);  // the curved shell leaves a gradient to follow
  EXPECT_LT(radial, 0.1 * radial_raw);
}

// The solver shifts on the force pass's Verlet list (ListNeighbors), built
// on earlier positions: it must find the same neighbours as a grid scan of
// the current ones, surface particles and the nearest-surface projection
// included. A disordered block with a free surface on all sides, a wall
// row below it and random velocities; the particles move by up to a
// quarter of the skin after the list is built (it is then still fresh).
TEST(ParticleShifting, OnTheNeighbourListEqualsTheGridScan) {
  ParticleSet<2> ps = disordered_block(0.3, 11);
  for (int i = 0; i < 30; ++i)
    ps.add(Vec<2>((i + 0.5) * kDp, -0.5 * kDp), Vec<2>::Zero(), 1000.0, 1000.0 * kDp * kDp,
           ParticleKind::Wall);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (auto& v : ps.velocity) v = Vec<2>(u(rng), u(rng));
  const Real skin = 0.1 * 2.0 * kH;
  NeighborList<2> list;
  list.build(ps.position, ps.kind, 2.0 * kH, skin);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid)
      ps.position[i] += 0.25 * skin * Vec<2>(u(rng), u(rng)) / 1.5;
  ASSERT_FALSE(list.stale(ps.position));
  ParticleSet<2> by_grid = ps, by_list = ps;
  NeighborGrid<2> grid(2.0 * kH);
  grid.build(ps.position);
  const Real dt = 0.2 * kH / 40.0;
  ShiftingSettings s;
  const int surface_grid =
      apply_particle_shifting(by_grid, grid, WendlandC2<2>(kH), kH, kDp, dt, s);
  const int surface_list =
      apply_particle_shifting(by_list, ListNeighbors<2>(list), WendlandC2<2>(kH), kH, kDp, dt, s);
  Real largest = 0.0, differ = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    largest = std::max(largest, (by_grid.position[i] - ps.position[i]).norm());
    differ = std::max(differ, (by_list.position[i] - by_grid.position[i]).norm());
  }
  std::printf(
      "[ measured ] %d surface particles; largest shift %.3e dp, list against grid %.1e dp\n",
      surface_list, largest / kDp, differ / kDp);
  EXPECT_EQ(surface_list, surface_grid);
  EXPECT_GT(surface_list, 40);
  EXPECT_GT(largest, 1e-3 * kDp);      // the shift did something
  EXPECT_LT(differ, 1e-12 * largest);  // the same up to the order of the sums
}

TEST(ParticleShifting, FluidAtRestDoesNotMove) {
  ParticleSet<2> ps = disordered_block(0.2, 5);
  const std::vector<Vec<2>> x0 = ps.position;
  shift_once(ps, 0.05 * kH);
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_EQ(ps.position[i], x0[i]);
}

}  // namespace
}  // namespace floatsph
