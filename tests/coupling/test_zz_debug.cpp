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
  auto& ps = run.particles();
  const double c0 = run.solver->options().c0;
  std::printf("c0 %g\n", c0);
  double num = 0, den = 0;
  for (std::size_t k = 0; k < sh.ids.size(); ++k) {
    if (sh.area[k] == 0) continue;
    int i = ps.index_of_id[sh.ids[k]];
    double z = ps.position[i][1];
    double ph = 1000 * 9.81 * (0.4 - z);
    if (k % 7 == 0) std::printf("  x %.4f z %.4f n (%.2f %.2f) p %.1f hydro %.1f ratio %.3f\n", ps.position[i][0], z, sh.normal[k][0], sh.normal[k][2], ps.pressure[i], ph, ps.pressure[i]/ph);
  }
}
TEST(Debug, Box) { dump("{name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.2], density: 500, motion: fixed}", {}); }
TEST(Debug, Circle) { dump("{name: cyl, shape: {type: circle, radius: 0.06}, position: [0.3, 0.2], density: 500, motion: fixed}", {}); }
TEST(Debug, BoxAdami) { dump("{name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.2], density: 500, motion: fixed}", {"scheme.boundary=adami"}); }
}
}
