// Probes on hand-built particle sets with known fields.
#include "sph/probes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sph/lattice.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

constexpr Real kDp = 0.01;

// Fluid [0, 0.4] x [0, top] in a tank with walls that carry other values.
ParticleSet<2> tank(Real top) {
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>(0.0, 0.0), Vec<2>(0.4, top), kDp);
  Lattice<2> lat;
  lat.dp = kDp;
  add_tank_walls<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(0.4, 0.5), 3, true, 1000.0);
  return ps;
}

template <int Dim>
Real measure(const ProbeSpec<Dim>& spec, const ParticleSet<Dim>& ps, KernelType k, Real h) {
  NeighborGrid<Dim> grid(2.0 * h);
  grid.build(ps.position);
  return make_probe<Dim>(spec, k, h, kDp)->measure(ps, grid);
}

TEST(Probes, PressureUniformFieldIsExact) {
  ParticleSet<2> ps = tank(0.3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const bool fluid = ps.kind[i] == ParticleKind::Fluid;
    ps.pressure[i] = fluid ? 1234.5 : 99999.0;  // walls must not count
    ps.density[i] = 1000.0 * (1.0 + 0.02 * u(rng));
    ps.mass[i] *= 1.0 + 0.1 * u(rng);
  }
  for (KernelType k : {KernelType::WendlandC2, KernelType::CubicSpline}) {
    const Real h = k == KernelType::WendlandC2 ? 1.5 * kDp : 1.3 * kDp;
    for (const Vec<2>& at : {Vec<2>(0.2, 0.15), Vec<2>(0.2, kDp), Vec<2>(0.0, 0.0),
                             Vec<2>(0.4, 0.3), Vec<2>(0.123, 0.2871), Vec<2>(-0.005, 0.1)}) {
      ProbeSpec<2> spec;
      spec.kind = ProbeKind::Pressure;
      spec.at = at;
      EXPECT_NEAR(measure(spec, ps, k, h), 1234.5, 1e-12 * 1234.5) << at.transpose();
    }
    // Far from any fluid: no data, 0.
    ProbeSpec<2> spec;
    spec.at = Vec<2>(0.2, 0.45);
    EXPECT_EQ(measure(spec, ps, k, h), 0.0);
  }
}

// A hydrostatic field p = rho g (H - z): in the interior of the lattice the
// Shepard interpolation is accurate to well below one particle's pressure step.
TEST(Probes, PressureLinearFieldInterior) {
  ParticleSet<2> ps = tank(0.3);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.pressure[i] = 9810.0 * (0.3 - ps.position[i][1]);
  const Real h = 1.5 * kDp;
  for (const Vec<2>& at : {Vec<2>(0.2, 0.15), Vec<2>(0.1234, 0.0777), Vec<2>(0.3, 0.2)}) {
    ProbeSpec<2> spec;
    spec.at = at;
    const Real expected = 9810.0 * (0.3 - at[1]);
    EXPECT_NEAR(measure(spec, ps, KernelType::WendlandC2, h), expected, 0.01 * 9810.0 * kDp)
        << at.transpose();
  }
}

TEST(Probes, ElevationOfFlatSurface) {
  for (Real top : {0.2, 0.12, 0.31}) {
    ParticleSet<2> ps = tank(top);
    for (KernelType k : {KernelType::WendlandC2, KernelType::CubicSpline}) {
      const Real h = k == KernelType::WendlandC2 ? 1.5 * kDp : 0.92 * std::sqrt(2.0) * kDp;
      for (Real x : {0.2, 0.0537, 0.35}) {
        ProbeSpec<2> spec;
        spec.kind = ProbeKind::Elevation;
        spec.at = Vec<2>(x, 123.0);  // vertical component ignored
        spec.line_lo = 0.0;
        spec.line_hi = 0.45;
        const Real z = measure(spec, ps, k, h);
        EXPECT_NEAR(z, top, 0.3 * kDp) << "top " << top << " x " << x;
        if (x == 0.2 && top == 0.2)
          std::printf("[ measured ] elevation of a flat surface at 0.2 m (%s): %.5f m\n",
                      k == KernelType::WendlandC2 ? "wendland" : "cubic", z);
      }
    }
  }
  // A line that never sees fluid gives its bottom; one that is full, its top.
  ParticleSet<2> ps = tank(0.2);
  ProbeSpec<2> spec;
  spec.kind = ProbeKind::Elevation;
  spec.at = Vec<2>(0.2, 0.0);
  spec.line_lo = 0.3;
  spec.line_hi = 0.45;
  EXPECT_EQ(measure(spec, ps, KernelType::WendlandC2, 1.5 * kDp), 0.3);
  spec.line_lo = 0.05;
  spec.line_hi = 0.1;
  EXPECT_EQ(measure(spec, ps, KernelType::WendlandC2, 1.5 * kDp), 0.1);
}

TEST(Probes, ElevationOfFlatSurface3D) {
  // A 3D block whose top is at 0.2 m; the probe line at an off-lattice point.
  ParticleSet<3> ps = test::fluid_block<3>(Vec<3>(0.0, 0.0, 0.0), Vec<3>(0.1, 0.1, 0.2), kDp);
  ProbeSpec<3> spec;
  spec.kind = ProbeKind::Elevation;
  spec.at = Vec<3>(0.051, 0.047, 0.0);
  spec.line_lo = 0.0;
  spec.line_hi = 0.3;
  EXPECT_NEAR(measure(spec, ps, KernelType::WendlandC2, 1.5 * kDp), 0.2, 0.3 * kDp);
}

TEST(Probes, FrontKineticEnergyMass) {
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>(0.0, 0.0), Vec<2>(0.3, 0.2), kDp);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.position[i] += Vec<2>(0.3 * kDp * u(rng), 0.3 * kDp * u(rng));
    ps.velocity[i] = Vec<2>(u(rng), u(rng));
    ps.mass[i] *= 1.0 + 0.2 * u(rng);
  }
  Real xmax = -1e9, xmin = 1e9, zmax = -1e9, ke = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    xmax = std::max(xmax, ps.position[i][0]);
    xmin = std::min(xmin, ps.position[i][0]);
    zmax = std::max(zmax, ps.position[i][1]);
    ke += 0.5 * ps.mass[i] * ps.velocity[i].squaredNorm();
    mass += ps.mass[i];
  }
  // Walls and body shells further out, moving and heavy: ignored by every probe.
  ps.add(Vec<2>(0.5, 0.5), Vec<2>(3.0, 4.0), 1000.0, 7.0, ParticleKind::Wall);
  ps.add(Vec<2>(-0.5, -0.5), Vec<2>(1.0, 1.0), 1000.0, 5.0, ParticleKind::Body, 0);
  const Real h = 1.5 * kDp;
  ProbeSpec<2> spec;
  spec.kind = ProbeKind::Front;
  spec.axis = 0;
  spec.direction = 1.0;
  EXPECT_EQ(measure(spec, ps, KernelType::WendlandC2, h), xmax);
  spec.direction = -1.0;
  EXPECT_EQ(measure(spec, ps, KernelType::WendlandC2, h), xmin);
  spec.axis = 1;
  spec.direction = 1.0;
  EXPECT_EQ(measure(spec, ps, KernelType::CubicSpline, h), zmax);
  spec.kind = ProbeKind::KineticEnergy;
  EXPECT_NEAR(measure(spec, ps, KernelType::WendlandC2, h), ke, 1e-13 * ke);
  spec.kind = ProbeKind::Mass;
  EXPECT_NEAR(measure(spec, ps, KernelType::WendlandC2, h), mass, 1e-13 * mass);
  // Names are kept.
  spec.name = "front_x";
  EXPECT_EQ(make_probe<2>(spec, KernelType::WendlandC2, h, kDp)->name(), "front_x");
}

TEST(Probes, KineticEnergyAndMass3D) {
  ParticleSet<3> ps = test::fluid_block<3>(Vec<3>::Zero(), Vec<3>::Constant(0.05), kDp);
  test::perturb(ps, 0.5, 0.0, 9);
  Real ke = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ke += 0.5 * ps.mass[i] * ps.velocity[i].squaredNorm();
    mass += ps.mass[i];
  }
  EXPECT_NEAR(mass, 125 * 1000.0 * 1e-6, 1e-15);
  ProbeSpec<3> spec;
  spec.kind = ProbeKind::KineticEnergy;
  EXPECT_NEAR(measure(spec, ps, KernelType::WendlandC2, 0.015), ke, 1e-13 * ke);
  spec.kind = ProbeKind::Mass;
  EXPECT_NEAR(measure(spec, ps, KernelType::WendlandC2, 0.015), mass, 1e-13 * mass);
}

}  // namespace
}  // namespace floatsph
