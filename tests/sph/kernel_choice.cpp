// One kernel and one viscosity choice: every listed value dispatches to its
// own type (no silent fallback to another), a value outside the enum is an
// error, and each user of the kernel outside the force model (Shepard filter,
// shifting, probes) weighs neighbours by the scene's kernel. The lists are
// walked from sph/kernel_list.def and sph/viscosity_list.def, so a new kernel
// or model is covered here without a new test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sph/fluid_solver.h"
#include "sph/kernel_dispatch.h"
#include "sph/particle_shifting.h"
#include "sph/probes.h"
#include "sph/shepard_filter.h"
#include "sph/viscosity_dispatch.h"
#include "tests/sph/sph_test_util.h"

namespace floatsph {
namespace {

constexpr Real kDp = 0.01, kH = 0.015;
const KernelType kUnlisted = static_cast<KernelType>(99);

template <int Dim>
void expect_kernels_dispatch_to_themselves() {
  std::set<std::string> names;
  for (const auto& [type, name] : kernel_names) {
    const KernelType got = with_kernel<Dim>(type, kH, [](const auto& k) {
      EXPECT_EQ(k.h, kH);
      return std::decay_t<decltype(k)>::type;
    });
    EXPECT_EQ(got, type) << name;
    const std::string dispatched_name =
        with_kernel<Dim>(type, kH, [](const auto& k) { return std::decay_t<decltype(k)>::name; });
    EXPECT_EQ(dispatched_name, name);
    EXPECT_EQ(kernel_name(type), name);
    EXPECT_EQ(kernel_from_name(name), type);
    names.insert(std::string(name));
  }
  EXPECT_EQ(names.size(), kernel_names.size());  // one name per kernel
  EXPECT_THROW(with_kernel<Dim>(kUnlisted, kH, [](const auto&) { return 0; }),
               std::invalid_argument);
}

TEST(KernelChoice, EveryKernelTypeDispatchesToItsOwnKernel2D) {
  expect_kernels_dispatch_to_themselves<2>();
}
TEST(KernelChoice, EveryKernelTypeDispatchesToItsOwnKernel3D) {
  expect_kernels_dispatch_to_themselves<3>();
}

TEST(KernelChoice, NamesAndUnknownValues) {
  EXPECT_EQ(kernel_from_name("wendland_c2"), KernelType::WendlandC2);
  EXPECT_EQ(kernel_from_name("cubic_spline"), KernelType::CubicSpline);
  EXPECT_EQ(kernel_name(KernelType::WendlandC2), "wendland_c2");
  EXPECT_EQ(kernel_name(KernelType::CubicSpline), "cubic_spline");
  EXPECT_FALSE(kernel_from_name("gaussian").has_value());
  EXPECT_THROW(kernel_name(kUnlisted), std::invalid_argument);
}

// The force model is built for the scene's kernel and viscosity model, for
// every pair of listed values, and reports the viscous time-step limit of
// that model only.
template <int Dim>
void expect_force_models_match_choice() {
  for (const auto& [kernel, kname] : kernel_names) {
    for (const auto& [visc, vname] : viscosity_names) {
      SchemeOptions<Dim> o;
      o.kernel = kernel;
      o.viscosity = visc;
      o.nu = 1e-6;
      const auto model = make_force_model(o);
      EXPECT_EQ(model->kernel(), kernel) << kname << " " << vname;
      EXPECT_EQ(model->viscosity(), visc) << kname << " " << vname;
      EXPECT_EQ(std::string(model->description()), kname);
      const bool laminar = visc == ViscosityType::Laminar || visc == ViscosityType::LaminarSps;
      if (laminar)
        EXPECT_EQ(model->viscous_dt_limit(), 0.125 * o.h * o.h / o.nu) << vname;
      else
        EXPECT_EQ(model->viscous_dt_limit(), std::numeric_limits<Real>::infinity()) << vname;
    }
  }
  SchemeOptions<Dim> o;
  o.kernel = kUnlisted;
  EXPECT_THROW(make_force_model(o), std::invalid_argument);
  o.kernel = KernelType::WendlandC2;
  o.viscosity = static_cast<ViscosityType>(99);
  EXPECT_THROW(make_force_model(o), std::invalid_argument);
}

TEST(KernelChoice, ForceModelIsBuiltForTheChosenKernelAndViscosity2D) {
  expect_force_models_match_choice<2>();
}
TEST(KernelChoice, ForceModelIsBuiltForTheChosenKernelAndViscosity3D) {
  expect_force_models_match_choice<3>();
}

// Every viscosity value dispatches to the policy of that type, built from
// the options (the coefficients the pair loop used before the list).
TEST(ViscosityChoice, EveryViscosityTypeDispatchesToItsOwnPolicy) {
  SchemeOptions<2> o;
  o.alpha = 0.02, o.c0 = 30.0, o.h = 0.013, o.nu = 2e-6, o.dp = 0.01;
  o.sps_cs = 0.15, o.sps_ci = 0.007;
  std::set<std::string> names;
  for (const auto& [type, name] : viscosity_names) {
    o.viscosity = type;
    const ViscosityType got =
        with_viscosity<2>(o, [](const auto& v) { return std::decay_t<decltype(v)>::type; });
    EXPECT_EQ(got, type) << name;
    names.insert(std::string(name));
  }
  EXPECT_EQ(names.size(), viscosity_names.size());
  for (const char* known : {"none", "artificial", "laminar", "laminar_sps"})
    EXPECT_EQ(names.count(known), 1u) << known;
  o.viscosity = ViscosityType::Artificial;
  EXPECT_EQ(with_viscosity<2>(o,
                              [](const auto& v) {
                                if constexpr (requires { v.alpha_c_h; }) return v.alpha_c_h;
                                return -1.0;
                              }),
            0.02 * 30.0 * 0.013);
  o.viscosity = ViscosityType::LaminarSps;
  const auto sps = LaminarSpsViscosity<2>::from_options(o);
  EXPECT_EQ(sps.laminar.four_nu, 4.0 * 2e-6);
  EXPECT_EQ(sps.dp, 0.01);
  EXPECT_EQ(sps.cs, 0.15);
  EXPECT_EQ(sps.ci, 0.007);
  o.viscosity = static_cast<ViscosityType>(99);
  EXPECT_THROW(with_viscosity<2>(o, [](const auto&) { return 0; }), std::invalid_argument);
}

// A fluid block with a non-linear pressure field, for the probe test.
ParticleSet<2> block_with_pressure_field() {
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>(0.0, 0.0), Vec<2>(0.3, 0.2), kDp);
  test::perturb(ps, 0.0, 0.01, 5);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec<2>& x = ps.position[i];
    ps.pressure[i] = 1000.0 + 2e5 * x[0] * x[0] * x[1] + 500.0 * std::sin(40.0 * x[1]);
  }
  return ps;
}

// sum_b p_b W V_b / sum_b W V_b over every fluid particle, by brute force.
template <class Kernel>
Real interpolated_pressure(const ParticleSet<2>& ps, const Vec<2>& at, const Kernel& k) {
  Real num = 0.0, den = 0.0;
  for (std::size_t b = 0; b < ps.size(); ++b) {
    const Real w = k.W((ps.position[b] - at).norm()) * ps.mass[b] / ps.density[b];
    num += ps.pressure[b] * w;
    den += w;
  }
  return num / den;
}

TEST(KernelUsers, PressureProbeInterpolatesWithTheScenesKernel) {
  const ParticleSet<2> ps = block_with_pressure_field();
  NeighborGrid<2> grid(2.0 * kH);
  grid.build(ps.position);
  ProbeSpec<2> spec;
  spec.kind = ProbeKind::Pressure;
  spec.at = Vec<2>(0.1234, 0.0871);
  std::vector<Real> by_kernel;
  for (const auto& [type, name] : kernel_names) {
    const Real expected = with_kernel<2>(
        type, kH, [&](const auto& k) { return interpolated_pressure(ps, spec.at, k); });
    const Real probe = make_probe<2>(spec, type, kH, kDp)->measure(ps, grid);
    EXPECT_NEAR(probe, expected, 1e-12 * std::abs(expected)) << name;
    std::printf("[ measured ] probe pressure with %s: %.6f Pa\n", std::string(name).c_str(), probe);
    by_kernel.push_back(expected);
  }
  for (std::size_t a = 0; a < by_kernel.size(); ++a)  // the kernels are told apart
    for (std::size_t b = a + 1; b < by_kernel.size(); ++b)
      EXPECT_GT(std::abs(by_kernel[a] - by_kernel[b]), 0.1) << a << " " << b;
  // Before the dispatch, an unlisted value silently built a Wendland probe.
  EXPECT_THROW(make_probe<2>(spec, kUnlisted, kH, kDp), std::invalid_argument);
}

// A small dam break with a swirl, so that one step moves particles and
// gives every fluid particle a velocity (shifting scales with |v|).
SchemeOptions<2> dam_options(KernelType kernel) {
  SchemeOptions<2> o;
  o.kernel = kernel;
  o.dp = kDp;
  o.h = kH;
  o.c0 = 20.0;
  o.gravity = Vec<2>(0.0, -9.81);
  return o;
}

ParticleSet<2> dam_particles() {
  ParticleSet<2> ps = test::fluid_block<2>(Vec<2>(0.0, 0.0), Vec<2>(0.2, 0.3), kDp);
  Lattice<2> lat;
  lat.dp = kDp;
  add_tank_walls<2>(ps, lat, Vec<2>(0.0, 0.0), Vec<2>(0.6, 0.5), 3, true, 1000.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    const Vec<2>& x = ps.position[i];
    ps.velocity[i] = 0.3 * Vec<2>(std::sin(20.0 * x[1]), std::cos(15.0 * x[0]));
    ps.density[i] *= 1.0 + 0.002 * std::sin(50.0 * x[0] + 30.0 * x[1]);
  }
  return ps;
}

Real max_density_difference(const ParticleSet<2>& a, const ParticleSet<2>& b) {
  Real m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a.density[i] - b.density[i]));
  return m;
}

Real max_position_difference(const ParticleSet<2>& a, const ParticleSet<2>& b) {
  Real m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, (a.position[i] - b.position[i]).norm());
  return m;
}

// The solver's Shepard pass equals the filter with the scene's kernel on
// the step's final positions, bit for bit, and differs from the other kernel's.
TEST(KernelUsers, ShepardFilterUsesTheScenesKernel) {
  for (const auto& [type, name] : kernel_names) {
    SchemeOptions<2> with = dam_options(type), without = with;
    with.shepard_every = 1;
    FluidSolver<2> filtered(with, dam_particles()), plain(without, dam_particles());
    filtered.step(1.0);
    plain.step(1.0);
    ASSERT_EQ(filtered.last_dt(), plain.last_dt());
    plain.rebuild_grid();
    for (const auto& [other, other_name] : kernel_names) {
      ParticleSet<2> by_hand = plain.particles();
      with_kernel<2>(other, kH,
                     [&](const auto& k) { apply_shepard_filter(by_hand, plain.grid(), k); });
      const Real diff = max_density_difference(filtered.particles(), by_hand);
      if (other == type) {
        EXPECT_EQ(diff, 0.0) << name;
      } else {
        std::printf("[ measured ] Shepard with %s against %s: max |drho| = %.3e kg/m3\n",
                    std::string(name).c_str(), std::string(other_name).c_str(), diff);
        EXPECT_GT(diff, 1e-3) << name << " vs " << other_name;
      }
    }
  }
}

// The same for particle shifting: positions after the solver's shift equal
// the shift with the scene's kernel, bit for bit.
TEST(KernelUsers, ParticleShiftingUsesTheScenesKernel) {
  for (const auto& [type, name] : kernel_names) {
    SchemeOptions<2> with = dam_options(type), without = with;
    with.shifting = true;
    FluidSolver<2> shifted(with, dam_particles()), plain(without, dam_particles());
    shifted.step(1.0);
    plain.step(1.0);
    ASSERT_EQ(shifted.last_dt(), plain.last_dt());
    // The solver shifts on its neighbour list while the step left it fresh.
    ASSERT_FALSE(plain.neighbor_list().stale(plain.particles().position));
    const Real moved = max_position_difference(shifted.particles(), plain.particles());
    EXPECT_GT(moved, 0.0) << name;  // the shift did something
    for (const auto& [other, other_name] : kernel_names) {
      ParticleSet<2> by_hand = plain.particles();
      with_kernel<2>(other, kH, [&](const auto& k) {
        apply_particle_shifting(by_hand, ListNeighbors<2>(plain.neighbor_list()), k, kH, kDp,
                                plain.last_dt(), with.shifting_settings);
      });
      const Real diff = max_position_difference(shifted.particles(), by_hand);
      if (other == type) {
        EXPECT_EQ(diff, 0.0) << name;
      } else {
        std::printf(
            "[ measured ] shifting with %s (max shift %.3e m) against %s: max |dx| = "
            "%.3e m\n",
            std::string(name).c_str(), moved, std::string(other_name).c_str(), diff);
        EXPECT_GT(diff, 0.05 * moved) << name << " vs " << other_name;
      }
    }
  }
}

}  // namespace
}  // namespace floatsph
