// The output contract of ARCHITECTURE.md on a short real run of
// configs/dam_break_2d.yaml through the command line: summary.json keys,
// probes.csv columns, particles.pvd listing files that exist, no leftovers.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <string>

#include "integration_util.h"
#include "tests/json_reader.h"

namespace floatsph::integration {

using test::Json;
using test::parse_json;
namespace {

TEST(OutputContract, DamBreak2dShortRun) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  const CommandResult r = run_floatsph({"run", scene_file("dam_break_2d.yaml").string(), "--out",
                                        out.string(), "--threads", "1", "--set", "time.end=0.05"},
                                       tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The one-screen summary on stdout and the start line on stderr.
  EXPECT_NE(r.out.find("dam_break_2d: finished"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("particle-steps/s"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("5000 fluid"), std::string::npos) << r.err;

  // summary.json
  const Json s = parse_json(read_text(out / "summary.json"));
  for (const char* key : {"status", "message", "dimension", "particles", "steps", "sim_time",
                          "wall_seconds", "particle_steps_per_second", "threads", "dp", "scene"})
    EXPECT_TRUE(s.contains(key)) << "summary.json has no " << key;
  EXPECT_EQ(s.at("status").get<std::string>(), "ok");
  EXPECT_TRUE(s.at("message").is_string());
  EXPECT_EQ(s.at("dimension").get<double>(), 2);
  // The column 1 m x 2 m at dp = 0.02: 50 x 100 lattice nodes.
  EXPECT_EQ(s.at("particles").at("fluid").get<double>(), 5000);
  EXPECT_GT(s.at("particles").at("wall").get<double>(), 0);
  EXPECT_EQ(s.at("particles").at("body").get<double>(), 0);
  EXPECT_GT(s.at("steps").get<double>(), 100);
  EXPECT_NEAR(s.at("sim_time").get<double>(), 0.05, 1e-9);
  EXPECT_GT(s.at("wall_seconds").get<double>(), 0);
  EXPECT_GT(s.at("particle_steps_per_second").get<double>(), 0);
  EXPECT_EQ(s.at("threads").get<double>(), 1);
  EXPECT_DOUBLE_EQ(s.at("dp").get<double>(), 0.02);
  // The fully resolved scene: the --set value and filled-in defaults.
  const Json& scene = s.at("scene");
  EXPECT_EQ(scene.at("name").get<std::string>(), "dam_break_2d");
  EXPECT_NEAR(scene.at("time").at("end").get<double>(), 0.05, 1e-12);
  EXPECT_TRUE(scene.at("time").at("dt_min").is_number());
  EXPECT_TRUE(scene.at("fluid").at("sound_speed").is_number());
  EXPECT_EQ(scene.at("scheme").at("kernel").get<std::string>(), "wendland_c2");

  // probes.csv
  const std::string probes_text = read_text(out / "probes.csv");
  EXPECT_EQ(probes_text.substr(0, probes_text.find('\n')),
            "t,front,p_wall,h_mid,kinetic_energy,mass");
  const Csv p = read_csv(out / "probes.csv");
  EXPECT_TRUE(p.parsed_all);
  // probe_interval 0.001 to t = 0.05: the t = 0 row and 50 more.
  EXPECT_NEAR(static_cast<double>(p.rows.size()), 51.0, 1.0);
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    EXPECT_EQ(p.widths[i], p.header.size()) << "row " << i;
    if (i > 0) {
      EXPECT_GT(p.rows[i][0], p.rows[i - 1][0]);
    }
  }
  EXPECT_DOUBLE_EQ(p.rows.front()[0], 0.0);
  EXPECT_NEAR(p.rows.back()[0], 0.05, 1e-12);
  // 5000 particles of 1000 kg/m3 x 0.02^2 m2 (per metre): 2000 kg/m, exactly kept.
  const int cm = p.column("mass");
  for (const auto& row : p.rows) EXPECT_NEAR(row[cm], 2000.0, 1e-9);

  // particles.pvd lists every particles/*.vtu, and each exists.
  const std::string pvd = read_text(out / "particles.pvd");
  std::regex file_re("file=\"([^\"]+)\"");
  std::set<std::string> listed;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), file_re);
       it != std::sregex_iterator(); ++it) {
    const std::string f = (*it)[1];
    EXPECT_TRUE(f.rfind("particles/", 0) == 0) << f;
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f << " is listed but missing";
    EXPECT_GT(fs::file_size(out / f), 100u);
    listed.insert(f);
  }
  // Snapshots at t = 0, 0.02, 0.04 and the end.
  EXPECT_EQ(listed.size(), 4u);
  std::size_t vtu_files = 0;
  for (const auto& e : fs::directory_iterator(out / "particles")) {
    ++vtu_files;
    EXPECT_TRUE(listed.count("particles/" + e.path().filename().string()))
        << e.path() << " is not listed in particles.pvd";
  }
  EXPECT_EQ(vtu_files, listed.size());

  // Nothing temporary left (hidden names), anywhere in the folder.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_NE(e.path().filename().string()[0], '.') << "left over: " << e.path();
  // No body files for a scene without bodies.
  EXPECT_FALSE(fs::exists(out / "bodies.csv"));
  EXPECT_FALSE(fs::exists(out / "moorings.csv"));
}

}  // namespace
}  // namespace floatsph::integration
