// Simulation::run with --threads N uses N threads for its own parallel
// regions only: the caller's OpenMP thread count is the same afterwards.
#include <gtest/gtest.h>
#include <omp.h>

#include "coupling_test_util.h"

namespace floatsph::test {
namespace {

TEST(ThreadCount, RunLeavesTheCallersOpenMpThreadCountAsItWas) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  TempDir tmp;
  const fs::path out = tmp.path() / "out";
  const SceneConfig scene = load_scene_from_string(
      R"(
dimension: 2
time: {end: 0.002, output_interval: 0.002, probe_interval: 0.002}
fluid:
  dp: 0.02
  sound_speed: 10
  blocks:
    - box: {min: [0.0, 0.0], max: [0.2, 0.1]}
domain:
  tank: {min: [0.0, 0.0], max: [0.2, 0.2], open_top: true}
output: {particles: false}
)",
      {}, "test_scene.yaml");
  RunOptions o;
  o.out_dir = out;
  o.quiet = true;
  o.threads = 1;
  {
    Simulation<2> sim(scene, o);
    const RunResult r = sim.run();
    EXPECT_EQ(r.exit_code, 0) << r.message;
    EXPECT_GT(r.steps, 0);
  }
  EXPECT_EQ(read_table(out / "probes.csv").rows.size(), 2u);  // t = 0 and the end
  EXPECT_EQ(omp_get_max_threads(), 2)
      << "Simulation::run changed the process's OpenMP thread count";
  omp_set_num_threads(before);
}

}  // namespace
}  // namespace floatsph::test
