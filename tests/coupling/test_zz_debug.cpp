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
void dump(const std::string& body, const std::vector<std::string>& ov) {
  CoupledRun<2> run(tank_2d(body), ov);
  const auto& sh = run.bodies->shell(0);
  double asum = 0; int nout = 0;
  for (std::size_t k = 0; k < sh.ids.size(); ++k) if (sh.area[k] > 0) asum += sh.area[k], ++nout;
  std::printf("shell %zu particles, %d outer, area sum %.5f\n", sh.ids.size(), nout, asum);
  run.run_to(0.3);
  run.solver->rebuild_grid();
  auto& ps = run.particles();
  const double c0 = run.solver->options().c0;
  std::printf("c0 %g\n", c0);
  const auto psurf = run.bodies->surface_pressures(ps, 0, run.time());
  double Fz = 0, Fzh = 0;
  for (std::size_t k = 0; k < sh.ids.size(); ++k) {
    if (sh.area[k] == 0) continue;
    int i = ps.index_of_id[sh.ids[k]];
    Vec3 xs = to_world3<2>(ps.position[i]) + sh.depth[k] * sh.normal[k];
    double ph = 1000 * 9.81 * (0.4 - xs[2]);
    Fz += -psurf[k] * sh.area[k] * sh.normal[k][2];
    Fzh += -ph * sh.area[k] * sh.normal[k][2];
    if (k % 3 == 0) std::printf("  x %.4f z %.4f n (%.2f %.2f) shell p %.1f surf p %.1f hydro(surf) %.1f  diff %.1f\n", xs[0], xs[2], sh.normal[k][0], sh.normal[k][2], ps.pressure[i], psurf[k], ph, psurf[k]-ph);
  }
  std::printf("Fz %.3f Fz(hydro at surface points) %.3f\n", Fz, Fzh);
}
TEST(Debug, Box) { dump("{name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.2], density: 500, motion: fixed}", {}); }
TEST(Debug, Circle) { dump("{name: cyl, shape: {type: circle, radius: 0.06}, position: [0.3, 0.2], density: 500, motion: fixed}", {}); }
TEST(Debug, BoxAdami) { dump("{name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.2], density: 500, motion: fixed}", {"scheme.boundary=adami"}); }
}
}
