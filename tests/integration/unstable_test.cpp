// A run that blows up stops, says when and where, keeps what it wrote and
// exits 1. The scene: a block of water thrown at the floor at 30 m/s with a
// sound speed of 5 m/s (Mach 6; `auto` would have chosen 300 m/s). The impact
// compresses the water past 2 rho0 within a few dozen steps, every time, and
// independently of the details of the scheme.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "integration_util.h"
#include "tests/json_reader.h"

namespace floatsph::integration {

using test::Json;
using test::parse_json;
namespace {

const char* kUnstable = R"(name: unstable
dimension: 2
time: {end: 0.05, probe_interval: 0.0005, output_interval: 0.001}
fluid:
  dp: 0.02
  sound_speed: 5
  blocks:
    - box: {min: [0, 0], max: [0.4, 0.4]}
      velocity: [0, -30]
domain:
  tank: {min: [0, 0], max: [1, 1]}
probes:
  - {name: front, type: front, axis: x}
  - {name: p_floor, type: pressure, at: [0.2, 0.0]}
)";

// The number after "unstable at t = " in `text`, or -1.
double failure_time(const std::string& text) {
  const std::string key = "unstable at t = ";
  const auto at = text.find(key);
  if (at == std::string::npos) return -1.0;
  return std::strtod(text.c_str() + at + key.size(), nullptr);
}

TEST(Unstable, StopsSaysWhenAndWhereKeepsOutputsExits1) {
  TempDir tmp;
  const fs::path file = tmp / "unstable.yaml";
  write_text(file, kUnstable);
  const fs::path out = tmp / "out";
  const CommandResult r = run_floatsph({"run", file.string(), "--out", out.string()}, tmp.path());
  std::printf("[ measured ] exit %d\n[ measured ] stdout: %s[ measured ] stderr: %s", r.exit_code,
              r.out.c_str(), r.err.c_str());
  EXPECT_EQ(r.exit_code, 1);
  // The message on stderr (an error) and in the one-screen summary.
  EXPECT_NE(r.err.find("unstable at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("unstable at t = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAILED"), std::string::npos) << r.out;
  const double t_fail = failure_time(r.err);
  EXPECT_GT(t_fail, 0.0);
  EXPECT_LT(t_fail, 0.05);
  // Where: the particle, its position, what went wrong.
  EXPECT_NE(r.err.find("at position ["), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fluid particle"), std::string::npos) << r.err;

  // summary.json is whole, says error and carries the message.
  const Json s = parse_json(read_text(out / "summary.json"));
  EXPECT_EQ(s.at("status").get<std::string>(), "error");
  EXPECT_NE(s.at("message").get<std::string>().find("unstable at t = "), std::string::npos) << s.at("message").get<std::string>();
  EXPECT_NE(r.err.find(s.at("message").get<std::string>()), std::string::npos);
  EXPECT_NEAR(s.at("sim_time").get<double>(), t_fail, 1e-5 * t_fail);
  EXPECT_GT(s.at("steps").get<double>(), 0);
  EXPECT_EQ(s.at("particles").at("fluid").get<double>(), 400);

  // probes.csv holds the rows written before the failure, each whole.
  const Csv p = read_csv(out / "probes.csv");
  ASSERT_EQ(p.header.size(), 3u);
  EXPECT_EQ(p.header[0], "t");
  EXPECT_EQ(p.header[1], "front");
  EXPECT_EQ(p.header[2], "p_floor");
  EXPECT_TRUE(p.parsed_all);
  EXPECT_GE(p.rows.size(), 3u);
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    EXPECT_EQ(p.widths[i], 3u) << "row " << i;
    if (i > 0) {
      EXPECT_GT(p.rows[i][0], p.rows[i - 1][0]);
    }
  }
  EXPECT_DOUBLE_EQ(p.rows.front()[0], 0.0);
  EXPECT_LE(p.rows.back()[0], t_fail * (1 + 1e-9));

  // The snapshots so far plus the state at the failure, all listed and present.
  const std::string pvd = read_text(out / "particles.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos);
  std::size_t vtu = 0;
  for (const auto& e : fs::directory_iterator(out / "particles")) {
    ++vtu;
    EXPECT_NE(pvd.find("particles/" + e.path().filename().string()), std::string::npos);
  }
  EXPECT_GE(vtu, 2u);
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_NE(e.path().filename().string()[0], '.') << "left over: " << e.path();
}

}  // namespace
}  // namespace floatsph::integration
