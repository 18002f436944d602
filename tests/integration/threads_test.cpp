// --threads 1 and --threads 2 give the same run. The physics loops are
// per-particle gathers (each particle sums its own neighbours in a fixed
// order) and the only OpenMP reductions are maxima, which do not depend on
// the order, so the results must be bit-identical, not merely close.
// (OMP_WAIT_POLICY=passive only keeps the 2-thread run from spinning for a
// descheduled partner on a shared machine; it does not change the results.)
#include <gtest/gtest.h>

#include <string>

#include "integration_util.h"
#include "tests/json_reader.h"

namespace floatsph::integration {

using test::Json;
using test::parse_json;
namespace {

TEST(Threads, OneAndTwoThreadsAreBitIdentical) {
  TempDir tmp;
  const std::string scene = scene_file("dam_break_2d.yaml").string();
  auto run = [&](const char* threads) {
    const fs::path out = tmp / (std::string("out_") + threads);
    const CommandResult r = run_floatsph(
        {"run", scene, "--out", out.string(), "--threads", threads, "--quiet", "--set",
         "time.end=0.05", "--set", "time.output_interval=0.05", "--set", "fluid.dp=0.04"},
        tmp.path(), "OMP_WAIT_POLICY=passive");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  };
  const fs::path one = run("1"), two = run("2");
  const std::string p1 = read_text(one / "probes.csv"), p2 = read_text(two / "probes.csv");
  ASSERT_FALSE(p1.empty());
  EXPECT_EQ(p1, p2) << "probes.csv differs between 1 and 2 threads";
  // The last snapshot holds every particle's position, velocity, pressure
  // and density in binary: the strongest check.
  const std::string v1 = read_text(one / "particles" / "particles_00001.vtu");
  const std::string v2 = read_text(two / "particles" / "particles_00001.vtu");
  ASSERT_GT(v1.size(), 1000u);
  EXPECT_TRUE(v1 == v2) << "the t = 0.05 s snapshot differs between 1 and 2 threads";
  const Json s1 = parse_json(read_text(one / "summary.json"));
  const Json s2 = parse_json(read_text(two / "summary.json"));
  EXPECT_EQ(s1.at("threads").get<double>(), 1);
  EXPECT_EQ(s2.at("threads").get<double>(), 2);
  EXPECT_EQ(s1.at("steps").get<double>(), s2.at("steps").get<double>());
}

}  // namespace
}  // namespace floatsph::integration
