#include <cmath>
#include <cstdio>
#include "tests/coupling/coupling_test_util.h"
namespace floatsph {
namespace {
using test::CoupledRun;
std::string tank_2d(const std::string& body, const std::string& extra = "") {
  return R"(
dimension: 2
time: {end: 0.4}
fluid:
  dp: 0.01
  blocks:
    - box: {min: [0.0, 0.0], max: [0.6, 0.4]}
domain:
  tank: {min: [0.0, 0.0], max: [0.6, 0.5], open_top: true}
output: {particles: false}
bodies:
  - )" + body + "\n" + extra;
}
}
}
namespace floatsph { namespace {
TEST(Debug, Box3D) {
  std::vector<std::string> ov; if (getenv("OV")) ov.push_back(getenv("OV"));
  test::CoupledRun<3> run(R"(
dimension: 3
time: {end: 0.4}
fluid:
  dp: 0.025
  blocks:
    - box: {min: [0.0, 0.0, 0.0], max: [0.4, 0.4, 0.25]}
domain:
  tank: {min: [0.0, 0.0, 0.0], max: [0.4, 0.4, 0.35], open_top: true}
output: {particles: false}
bodies:
  - {name: box, shape: {type: box, size: [0.2, 0.2, 0.1]}, position: [0.2, 0.2, 0.125],
     density: 500, motion: fixed}
)", ov);
  const auto& sh = run.bodies->shell(0);
  std::printf("shell %zu\n", sh.ids.size());
  run.run_to(0.06);
  auto& ps = run.particles();
  std::vector<std::pair<double,int>> v;
  for (std::size_t i = 0; i < ps.size(); ++i) if (ps.kind[i]==ParticleKind::Fluid) v.push_back({ps.velocity[i].norm(), (int)i});
  std::sort(v.rbegin(), v.rend());
  for (int k = 0; k < 15; ++k) { int i = v[k].second; std::printf("|v| %.3f x (%.4f %.4f %.4f) v (%.3f %.3f %.3f) rho %.2f\n", v[k].first, ps.position[i][0], ps.position[i][1], ps.position[i][2], ps.velocity[i][0], ps.velocity[i][1], ps.velocity[i][2], ps.density[i]); }
  // shell densities
  double mn=1e9,mx=0; for (auto id: sh.ids) { int i = ps.index_of_id[id]; mn=std::min(mn,ps.density[i]); mx=std::max(mx,ps.density[i]); }
  std::printf("shell density %.3f..%.3f\n", mn, mx);
}
}}
namespace floatsph { namespace {
TEST(Debug, PaperPressure) {
  std::vector<std::string> ov; if (getenv("OV")) ov.push_back(getenv("OV"));
  test::CoupledRun<2> run(R"(
dimension: 2
time: {end: 0.4}
fluid:
  dp: 0.01
  blocks:
    - box: {min: [0.0, 0.0], max: [0.6, 0.4]}
domain:
  tank: {min: [0.0, 0.0], max: [0.6, 0.5], open_top: true}
output: {particles: false}
probes:
  - {name: e1, type: elevation, x: 0.05}
bodies:
  - {name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.2], density: 500, motion: fixed}
)", ov);
  for (double T : {0.6}) {
    run.run_to(T);
    run.solver->rebuild_grid();
    auto& ps = run.particles();
    const auto& grid = run.solver->grid();
    WendlandC2<2> kw(run.solver->options().h); CubicSpline<2> kc(run.solver->options().h);
    bool cubic = run.solver->options().kernel == KernelType::CubicSpline;
    auto sample = [&](double x, double z) {
      double sw = 0, sp = 0;
      grid.for_each_near_point(Vec<2>(x, z), ps.position, [&](int f, const Vec<2>& r, Real r2) {
        if (ps.kind[f] != ParticleKind::Fluid) return;
        double W = cubic ? kc.W(std::sqrt(r2)) : kw.W(std::sqrt(r2));
        sw += W; sp += (ps.pressure[f] + ps.density[f] * Vec<2>(0, -9.81).dot(r)) * W; });
      return sp / sw; };
    std::printf("t %.2f:", run.time());
    for (double z : {0.05, 0.14, 0.26, 0.35}) std::printf("  far z %.2f: %.1f (hyd %.1f)", z, sample(0.08, z), 1000*9.81*(0.4-z));
    std::printf("\n        near: below box z 0.14 %.1f, above box 0.26 %.1f\n", sample(0.3, 0.14), sample(0.3, 0.26));
    for (double z : {0.125, 0.135, 0.145, 0.15, 0.25, 0.255, 0.265, 0.275}) std::printf("   z %.3f: %.1f (hyd %.1f) diff %.1f\n", z, sample(0.3, z), 1000*9.81*(0.4-z), sample(0.3,z)-1000*9.81*(0.4-z));
    {
      const auto& sh = run.bodies->shell(0);
      const auto pp = run.bodies->surface_pressures(ps, 0, run.time());
      double Fz = 0;
      for (std::size_t k = 0; k < pp.size(); ++k) {
        Vec3 x = Vec3(0.3, 0, 0.2) + sh.surface_point[k];
        double hyd = 9810 * (0.4 - x[2]);
        Fz += -pp[k] * sh.surface_area[k] * sh.surface_normal[k][2];
        if (std::abs(sh.surface_normal[k][2]) > 0.5) std::printf("  surf x %.3f z %.3f p %.1f diff %.1f\n", x[0], x[2], pp[k], pp[k]-hyd);
      }
      std::printf(" Fz %.2f\n", Fz);
    }
    // particle pressures of the first fluid layers under the centre
    for (std::size_t i = 0; i < ps.size(); ++i) if (ps.kind[i]==ParticleKind::Fluid && std::abs(ps.position[i][0]-0.305)<0.004 && ps.position[i][1] > 0.11 && ps.position[i][1] < 0.3) std::printf("     particle z %.4f p %.1f hyd %.1f diff %.1f\n", ps.position[i][1], ps.pressure[i], 9810*(0.4-ps.position[i][1]), ps.pressure[i]-9810*(0.4-ps.position[i][1]));
  }
}
}}
namespace floatsph { namespace {
TEST(Debug, PaperFloat) {
  std::vector<std::string> ov; if (getenv("OV")) ov.push_back(getenv("OV"));
  test::CoupledRun<2> run(R"(
dimension: 2
time: {end: 1.5}
fluid:
  dp: 0.01
  sound_speed: 15
  blocks:
    - box: {min: [0.0, 0.0], max: [0.6, 0.2]}
domain:
  tank: {min: [0.0, 0.0], max: [0.6, 0.4], open_top: true}
bodies:
  - name: box
    shape: {type: box, size: [0.2, 0.1]}
    position: [0.3, 0.22]
    density: 500
moorings:
  - {name: damper, body: box, anchor: [0.3, 1.27], fairlead: [0, 0], law: linear, k1: 0, rest_length: 1.0, damping: 200, two_sided: true}
)", ov);
  run.bodies->set_reduce_both(true);
  Vec3 Fp = Vec3::Zero(), Fi = Vec3::Zero(); double T = 0;
  run.run_to(1.5, [&]() { if (run.time() < 1.0) return; double dt = run.solver->last_dt(); T += dt;
    Fp += dt * run.bodies->last_wrench(0, WrenchMethod::Pairwise).force; Fi += dt * run.bodies->last_wrench(0, WrenchMethod::PressureIntegration).force; });
  Fp /= T; Fi /= T;
  std::printf("mg %.2f  pairwise Fz %.2f  PI Fz %.2f  z %.5f\n", 10*9.81, Fp.z(), Fi.z(), run.bodies->engine().state(0).position.z());
  auto& ps = run.particles();
  // bottom fluid particles under the box centre
  for (std::size_t i = 0; i < ps.size(); ++i) if (ps.kind[i]==ParticleKind::Fluid && std::abs(ps.position[i][0]-0.305)<0.004 && ps.position[i][1] > 0.09 && ps.position[i][1] < 0.2) std::printf("  particle z %.4f p %.1f\n", ps.position[i][1], ps.pressure[i]);
  const auto& sh = run.bodies->shell(0);
  for (auto id : sh.ids) { int i = ps.index_of_id[id]; if (std::abs(ps.position[i][0]-0.305)<0.004) std::printf("  shell z %.4f p %.1f rho %.3f\n", ps.position[i][1], ps.pressure[i], ps.density[i]); }
}
}}
