// The surface pressure of pressure integration weighs the fluid by the
// scene's kernel: for each listed kernel, the surface pressures that the
// force pass extrapolates to the body's surface samples (sph/wall_pressure.h)
// on a known non-linear density field equal the Shepard interpolation with
// that kernel and the hydrostatic correction, computed here by brute force,
// and the two kernels give different values. Every YAML kernel and viscosity
// name is a solver kernel or model (no fallback in the mapping).
#include <cmath>
#include <cstdio>
#include <string>

#include "configs/config_enums.h"
#include "sph/kernel_dispatch.h"
#include "sph/viscosity_dispatch.h"
#include "tests/coupling/coupling_test_util.h"

namespace floatsph {
namespace {

const char* kScene = R"(
dimension: 2
gravity: [0, -9.81]
time: {end: 1}
fluid:
  dp: 0.01
  sound_speed: 10
  blocks:
    - box: {min: [0.0, 0.0], max: [0.5, 0.4]}
domain:
  tank: {min: [0.0, 0.0], max: [0.5, 0.5]}
bodies:
  - name: box
    shape: {type: box, size: [0.12, 0.08]}
    position: [0.25, 0.2]
    density: 500
    motion: fixed
coupling: {force: pressure_integration}
)";

// p_s = sum_f (p_f + rho_f g . (x_s - x_f)) W_sf / sum_f W_sf (a fixed body:
// no acceleration), over every fluid particle, with kernel k.
template <class Kernel>
std::vector<Real> surface_pressures_by_hand(const ParticleSet<2>& ps, const BodyShell& sh,
                                            const RigidPose& pose, const Vec<2>& g,
                                            const Kernel& k) {
  std::vector<Real> out;
  for (const Vec3& local : sh.surface_point) {
    const Vec<2> xs = from_world3<2>(pose.center + pose.rotation * local);
    Real sum_w = 0.0, sum_p = 0.0;
    for (std::size_t f = 0; f < ps.size(); ++f) {
      if (ps.kind[f] != ParticleKind::Fluid) continue;
      const Vec<2> r = xs - ps.position[f];
      const Real W = k.W(r.norm());
      sum_w += W;
      sum_p += (ps.pressure[f] + ps.density[f] * g.dot(r)) * W;
    }
    out.push_back(sum_w > 0.0 ? sum_p / sum_w : 0.0);
  }
  return out;
}

TEST(KernelChoice, SurfacePressureUsesTheScenesKernel) {
  std::vector<std::vector<Real>> by_kernel;
  for (const auto& [type, name] : kernel_names) {
    test::CoupledRun<2> run(kScene, {"scheme.kernel=" + std::string(name)});
    ASSERT_NE(run.bodies, nullptr);
    const auto& o = run.solver->options();
    EXPECT_EQ(o.kernel, type) << name;
    ParticleSet<2>& ps = run.particles();
    // A density field whose pressure (the force pass takes it from the
    // equation of state) is far from hydrostatic.
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Vec<2>& x = ps.position[i];
      ps.density[i] = 1000.0 * (1.0 + 0.03 * x[0] * x[0] * x[1] + 0.004 * std::sin(60.0 * x[1]) +
                                0.002 * std::cos(40.0 * x[0]));
    }
    // One vanishing step: the force pass at the body's surface samples, the
    // particles as they were (at rest, the step moves nothing measurable).
    run.solver->step(1e-14);
    const std::vector<Real> got = run.bodies->surface_pressures(run.solver->derivatives(), 0);
    const std::vector<Real> expected = with_kernel<2>(type, o.h, [&](const auto& k) {
      return surface_pressures_by_hand(ps, run.bodies->shell(0), run.bodies->pose_at(0, 0.0),
                                       o.gravity, k);
    });
    ASSERT_EQ(got.size(), expected.size());
    ASSERT_GT(got.size(), 10u);
    for (std::size_t k = 0; k < got.size(); ++k)
      EXPECT_NEAR(got[k], expected[k], 1e-11 * std::abs(expected[k])) << name << " element " << k;
    by_kernel.push_back(expected);
  }
  ASSERT_GE(by_kernel.size(), 2u);
  Real max_diff = 0.0;  // between the first two kernels of the list
  for (std::size_t k = 0; k < by_kernel[0].size(); ++k)
    max_diff = std::max(max_diff, std::abs(by_kernel[0][k] - by_kernel[1][k]));
  std::printf("[ measured ] surface pressure, %s against %s: max |dp| = %.3f Pa\n",
              std::string(kernel_names[0].second).c_str(),
              std::string(kernel_names[1].second).c_str(), max_diff);
  EXPECT_GT(max_diff, 1.0);  // the kernels are told apart
}

TEST(KernelChoice, EveryYamlKernelNameIsASolverKernel) {
  for (const std::string& name : enum_names<KernelType>()) {
    EXPECT_TRUE(kernel_from_name(name).has_value()) << name;
    test::CoupledRun<2> run(kScene, {"scheme.kernel=" + name});
    EXPECT_EQ(kernel_name(run.solver->options().kernel), name);
  }
  EXPECT_EQ(enum_names<KernelType>().size(), kernel_names.size());
}

TEST(KernelChoice, EveryYamlViscosityNameIsASolverModel) {
  for (const std::string& name : enum_names<ViscosityType>()) {
    test::CoupledRun<2> run(kScene, {"scheme.viscosity.model=" + name});
    int found = 0;
    for (const auto& [type, solver_name] : viscosity_names) {
      if (solver_name != name) continue;
      ++found;
      EXPECT_EQ(run.solver->options().viscosity, type) << name;
    }
    EXPECT_EQ(found, 1) << name;
  }
  EXPECT_EQ(enum_names<ViscosityType>().size(), viscosity_names.size());
}

}  // namespace
}  // namespace floatsph
