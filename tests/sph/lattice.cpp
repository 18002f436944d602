// Particle placement: fluid boxes, tank walls, hydrostatic initial density.
#include "sph/lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <tuple>

#include "sph/neighbor_grid.h"

namespace floatsph {
namespace {

// Lattice index of a node origin + (i + 1/2) dp, checking that x is a node.
template <int Dim>
std::array<long, 3> node_index(const Vec<Dim>& x, const Lattice<Dim>& lat) {
  std::array<long, 3> k{0, 0, 0};
  for (int d = 0; d < Dim; ++d) {
    const Real s = (x[d] - lat.origin[d]) / lat.dp - 0.5;
    k[d] = std::lround(s);
    EXPECT_NEAR(s, static_cast<Real>(k[d]), 1e-9) << "not a lattice node: " << x.transpose();
  }
  return k;
}

TEST(Lattice, FluidBox2DCountAndNodes) {
  ParticleSet<2> ps;
  Lattice<2> lat;
  lat.dp = 0.02;
  const std::size_t n =
      add_fluid_box<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(1.0, 2.0), 1000.0, Vec<2>(0.5, -0.25));
  EXPECT_EQ(n, 5000u);
  ASSERT_EQ(ps.size(), 5000u);
  std::set<std::array<long, 3>> seen;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto k = node_index<2>(ps.position[i], lat);
    EXPECT_GE(k[0], 0);
    EXPECT_LT(k[0], 50);
    EXPECT_GE(k[1], 0);
    EXPECT_LT(k[1], 100);
    EXPECT_NEAR(ps.position[i][0], (k[0] + 0.5) * 0.02, 1e-12);
    EXPECT_NEAR(ps.position[i][1], (k[1] + 0.5) * 0.02, 1e-12);
    seen.insert(k);
    EXPECT_EQ(ps.kind[i], ParticleKind::Fluid);
    EXPECT_EQ(ps.velocity[i], Vec<2>(0.5, -0.25));
    EXPECT_EQ(ps.density[i], 1000.0);
    EXPECT_DOUBLE_EQ(ps.mass[i], 1000.0 * 0.02 * 0.02);
    EXPECT_EQ(ps.body[i], -1);
    EXPECT_EQ(ps.id[i], static_cast<int>(i));
    EXPECT_EQ(ps.index_of_id[i], static_cast<int>(i));
  }
  EXPECT_EQ(seen.size(), 5000u);  // all distinct
}

TEST(Lattice, FluidBox3DAndOffsetOrigin) {
  ParticleSet<3> ps;
  Lattice<3> lat;
  lat.dp = 0.01;
  EXPECT_EQ(add_fluid_box<3>(ps, lat, Vec<3>(0.0, 0.0, 0.0), Vec<3>(0.1, 0.2, 0.05), 1000.0,
                             Vec<3>::Zero()),
            1000u);
  EXPECT_DOUBLE_EQ(ps.mass[0], 1000.0 * 1e-6);
  // A box whose faces are not on the lattice lines: only nodes inside.
  ParticleSet<2> p2;
  Lattice<2> lat2;
  lat2.dp = 0.01;
  lat2.origin = Vec<2>(0.003, -0.002);
  const Vec<2> lo(0.0, 0.0), hi(0.1, 0.05);
  const std::size_t n = add_fluid_box<2>(p2, lat2, lo, hi, 1000.0, Vec<2>::Zero());
  // x nodes 0.008 .. 0.098 (10), z nodes 0.003 .. 0.043 (5)
  EXPECT_EQ(n, 50u);
  for (const auto& x : p2.position) {
    node_index<2>(x, lat2);
    EXPECT_GT(x[0], lo[0]);
    EXPECT_LT(x[0], hi[0]);
    EXPECT_GT(x[1], lo[1]);
    EXPECT_LT(x[1], hi[1]);
  }
  // Two adjacent boxes sharing a face: no node twice.
  ParticleSet<2> p3;
  add_fluid_box<2>(p3, lat2, Vec<2>(0.003, 0.0), Vec<2>(0.103, 0.1), 1000.0, Vec<2>::Zero());
  add_fluid_box<2>(p3, lat2, Vec<2>(0.103, 0.0), Vec<2>(0.203, 0.1), 1000.0, Vec<2>::Zero());
  std::set<std::array<long, 3>> seen;
  for (const auto& x : p3.position) seen.insert(node_index<2>(x, lat2));
  EXPECT_EQ(seen.size(), p3.size());
  EXPECT_EQ(p3.size(), 200u);
}

// Chebyshev distance from x to the box [lo, hi] (0 inside).
template <int Dim>
Real outside_distance(const Vec<Dim>& x, const Vec<Dim>& lo, const Vec<Dim>& hi) {
  Real d = 0.0;
  for (int k = 0; k < Dim; ++k) d = std::max({d, lo[k] - x[k], x[k] - hi[k]});
  return d;
}

template <int Dim>
void check_tank(const Vec<Dim>& lo, const Vec<Dim>& hi, Real dp, int layers, bool open_top,
                std::size_t expected_count) {
  SCOPED_TRACE(std::string(open_top ? "open" : "closed") + " tank, " + std::to_string(Dim) + "D");
  ParticleSet<Dim> ps;
  Lattice<Dim> lat;
  lat.dp = dp;
  lat.origin = lo;
  const std::size_t n = add_tank_walls<Dim>(ps, lat, lo, hi, layers, open_top, 1000.0);
  EXPECT_EQ(n, expected_count);
  ASSERT_EQ(ps.size(), n);
  constexpr int up = vertical_axis<Dim>();
  std::set<std::array<long, 3>> seen;
  std::vector<int> per_layer(layers, 0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec<Dim>& x = ps.position[i];
    EXPECT_EQ(ps.kind[i], ParticleKind::Wall);
    seen.insert(node_index<Dim>(x, lat));
    const Real dist = outside_distance<Dim>(x, lo, hi);
    EXPECT_GT(dist, 0.0) << "wall particle inside the interior at " << x.transpose();
    // (k + 1/2) dp from the interior, k < layers.
    const Real k = dist / dp - 0.5;
    EXPECT_NEAR(k, std::round(k), 1e-9) << x.transpose();
    const int layer = static_cast<int>(std::lround(k));
    ASSERT_GE(layer, 0);
    ASSERT_LT(layer, layers) << x.transpose();
    ++per_layer[layer];
    if (open_top) {
      EXPECT_LT(x[up], hi[up]) << "wall above an open top";
    }
    // The normal points into the fluid, unit length.
    EXPECT_NEAR(ps.boundary_normal[i].norm(), 1.0, 1e-12);
    const Vec<Dim> inward = (lo + hi) / 2 - x;
    EXPECT_GT(ps.boundary_normal[i].dot(inward), 0.0);
    EXPECT_DOUBLE_EQ(ps.mass[i], 1000.0 * std::pow(dp, Dim));
  }
  EXPECT_EQ(seen.size(), ps.size()) << "duplicated wall particle";
  for (int l = 0; l < layers; ++l) EXPECT_GT(per_layer[l], 0) << "layer " << l;
  // Layers grow outwards.
  for (int l = 1; l < layers; ++l) EXPECT_GT(per_layer[l], per_layer[l - 1]);
}

TEST(Lattice, TankWalls2D) {
  const Vec<2> lo(0.0, 0.0), hi(0.4, 0.3);
  // (40 + 6) x (30 + 6) nodes minus the 40 x 30 interior.
  check_tank<2>(lo, hi, 0.01, 3, false, 46 * 36 - 1200);
  // Open top: (40 + 6) x (30 + 3) minus the interior.
  check_tank<2>(lo, hi, 0.01, 3, true, 46 * 33 - 1200);
  // Off the origin, other dp and layer count.
  check_tank<2>(Vec<2>(-1.0, 2.0), Vec<2>(-0.5, 2.25), 0.0125, 4, true, 48 * 24 - 40 * 20);
}

TEST(Lattice, TankWalls3D) {
  const Vec<3> lo(0.0, 0.0, 0.0), hi(0.1, 0.1, 0.1);
  check_tank<3>(lo, hi, 0.01, 2, false, 14 * 14 * 14 - 1000);
  check_tank<3>(lo, hi, 0.01, 2, true, 14 * 14 * 12 - 1000);
}

TEST(Lattice, LayersForSupport) {
  EXPECT_EQ(layers_for_support(0.015, 0.01), 3);
  EXPECT_EQ(layers_for_support(0.02, 0.01), 4);
  EXPECT_EQ(layers_for_support(0.92 * std::sqrt(2.0) * 0.01, 0.01), 3);
  EXPECT_EQ(layers_for_support(1.3e-2, 1e-2), 3);
}

// Fluid filling a tank: fluid and wall particles never closer than dp, even
// when the tank size is not a whole number of dp.
// (Fixed) when a tank face falls on a lattice node (tank size an odd multiple
// of dp/2, e.g. 0.405 m at dp = 0.01, 1.61 m at dp = 0.02), add_fluid_box
// (sph/lattice.cpp:17-18, node_range keeps nodes within kTol of hi) places a
// fluid particle on that node and add_tank_walls (sph/lattice.cpp:92, strict
// x < hi) also places a wall particle there: coincident fluid/wall pairs
// (30 for the 0.405 m tank: the whole right wall column).
TEST(Lattice, FluidFillingTankDoesNotOverlapWalls) {
  for (const Vec<2>& hi :
       {Vec<2>(0.4, 0.3), Vec<2>(0.405, 0.3), Vec<2>(1.61, 0.3), Vec<2>(0.4037, 0.2551)}) {
    for (Real dp : {0.01, 0.02}) {
      ParticleSet<2> ps;
      Lattice<2> lat;
      lat.dp = dp;
      add_fluid_box<2>(ps, lat, Vec<2>(0.0, 0.0), hi, 1000.0, Vec<2>::Zero());
      add_tank_walls<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(hi[0], hi[1] + 0.1), 3, true, 1000.0);
      NeighborGrid<2> grid(0.999 * dp);
      grid.build(ps.position);
      int close = 0;
      for (int i = 0; i < static_cast<int>(ps.size()); ++i)
        grid.for_each_neighbor(i, ps.position, [&](int j, const Vec<2>&, Real) {
          if (close++ < 3)
            ADD_FAILURE() << "dp " << dp << " tank " << hi.transpose() << ": particles " << i
                          << " (" << static_cast<int>(ps.kind[i]) << ") and " << j << " ("
                          << static_cast<int>(ps.kind[j]) << ") at " << ps.position[i].transpose()
                          << " / " << ps.position[j].transpose();
        });
      EXPECT_EQ(close, 0) << "dp " << dp << " tank " << hi.transpose();
    }
  }
}

TEST(Lattice, HydrostaticDensity) {
  const Real dp = 0.01, g = 9.81, H = 0.3;
  ParticleSet<2> ps;
  Lattice<2> lat;
  lat.dp = dp;
  add_fluid_box<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(0.4, H), 1000.0, Vec<2>::Zero());
  add_tank_walls<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(0.4, 0.5), 3, true, 1000.0);
  TaitEquationOfState eos;
  eos.c0 = 20.0;
  set_hydrostatic_density<2>(ps, eos, Vec<2>(0.0, -g), dp);
  int checked_fluid = 0, checked_bottom = 0, checked_side = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec<2>& x = ps.position[i];
    const Real depth = H - x[1];
    const Real expected = depth > 0.0 ? eos.density(eos.rho0 * g * depth) : eos.rho0;
    EXPECT_NEAR(ps.density[i], expected, 1e-12 * expected)
        << static_cast<int>(ps.kind[i]) << " at " << x.transpose();
    if (ps.kind[i] == ParticleKind::Fluid) {
      ++checked_fluid;
    } else if (x[1] < 0.0) {
      ++checked_bottom;
    } else {
      ++checked_side;
    }
  }
  EXPECT_EQ(checked_fluid, 1200);
  EXPECT_GT(checked_bottom, 100);
  EXPECT_GT(checked_side, 100);
  // One known value: a particle at z = 0.105 (depth 0.195 m).
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (std::abs(ps.position[i][1] - 0.105) < 1e-9 && ps.kind[i] == ParticleKind::Fluid) {
      const Real p = 1000.0 * g * 0.195;
      EXPECT_NEAR(ps.density[i], 1000.0 * std::pow(1.0 + p / eos.B(), 1.0 / 7.0), 1e-9);
    }
  // No gravity: densities untouched.
  ParticleSet<2> q;
  add_fluid_box<2>(q, lat, Vec<2>(0.0, 0.0), Vec<2>(0.1, 0.1), 1000.0, Vec<2>::Zero());
  set_hydrostatic_density<2>(q, eos, Vec<2>::Zero(), dp);
  for (Real r : q.density) EXPECT_EQ(r, 1000.0);
}

// A stepped free surface: every lattice column has its own height, and each
// particle must get the depth below the top of its own column.
// (Fixed) sph/lattice.cpp set_hydrostatic_density, key_of() keys columns by
// std::lround(x / dp). Nodes sit at (i + 1/2) dp, so x / dp is a half-integer
// and lround rounds it either way depending on the last bit: e.g. with dp =
// 0.01 the columns at x = 0.145 and x = 0.155 both get key 15 (first of 16
// collisions for i < 400). Two merged columns share the higher surface, and
// the other column is then looked up through the neighbour search.
template <int Dim>
void check_stepped_surface() {
  const Real dp = 0.01, g = 9.81;
  ParticleSet<Dim> ps;
  Lattice<Dim> lat;
  lat.dp = dp;
  auto top_of = [&](long i, long j) { return dp * (10 + (i * 3 + j * 5) % 7); };
  const int nx = Dim == 2 ? 100 : 30, ny = Dim == 2 ? 1 : 30;
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) {
      Vec<Dim> lo = Vec<Dim>::Zero(), hi;
      lo[0] = i * dp;
      hi[0] = (i + 1) * dp;
      if constexpr (Dim == 3) lo[1] = j * dp, hi[1] = (j + 1) * dp;
      hi[Dim - 1] = top_of(i, j);
      add_fluid_box<Dim>(ps, lat, lo, hi, 1000.0, Vec<Dim>::Zero());
    }
  TaitEquationOfState eos;
  eos.c0 = 20.0;
  Vec<Dim> gravity = Vec<Dim>::Zero();
  gravity[Dim - 1] = -g;
  set_hydrostatic_density<Dim>(ps, eos, gravity, dp);
  int wrong = 0;
  std::set<long> wrong_columns;
  for (std::size_t a = 0; a < ps.size(); ++a) {
    const long i = static_cast<long>(std::floor(ps.position[a][0] / dp));
    const long j = Dim == 3 ? static_cast<long>(std::floor(ps.position[a][1] / dp)) : 0;
    const Real depth = top_of(i, j) - ps.position[a][Dim - 1];
    const Real expected = eos.density(eos.rho0 * g * depth);
    if (std::abs(ps.density[a] - expected) > 1e-9 * expected) {
      ++wrong;
      if (wrong_columns.insert(i * 1000 + j).second && wrong_columns.size() <= 3)
        ADD_FAILURE() << Dim << "D column (" << i << ", " << j
                      << ") at x = " << ps.position[a].transpose() << ": rho " << ps.density[a]
                      << ", expected " << expected << " (depth " << depth << " m below its own top "
                      << top_of(i, j) << ")";
    }
  }
  EXPECT_EQ(wrong, 0) << "particles in " << wrong_columns.size() << " columns";
}

TEST(Lattice, HydrostaticDensitySteppedSurface2D) {
  check_stepped_surface<2>();
}
TEST(Lattice, HydrostaticDensitySteppedSurface3D) {
  check_stepped_surface<3>();
}

}  // namespace
}  // namespace floatsph
