// Checkpoint and restart (README "Checkpoint and restart"): a run restarted
// from a checkpoint written half-way writes the same bodies.csv, probes.csv,
// moorings.csv and snapshots, byte for byte, as the run that went on
// uninterrupted, in 2D (a free body on two moorings beside a prescribed
// paddle) and in 3D (a free body); SIGTERM writes a checkpoint and exits
// with 143; a checkpoint of another scene or format version is refused
// with exit 2.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "integration_util.h"

extern char** environ;

namespace floatsph::integration {
namespace {

const std::vector<std::string> kMoored2d = {
    "--set", "time.end=0.3", "--set", "fluid.dp=0.02", "--set", "time.output_interval=0.1"};
const std::vector<std::string> kFloating3d = {
    "--set", "time.end=0.08", "--set", "fluid.dp=0.05", "--set", "time.output_interval=0.04"};

std::vector<std::string> args(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

void expect_same_file(const fs::path& a, const fs::path& b) {
  ASSERT_TRUE(fs::exists(a)) << a;
  ASSERT_TRUE(fs::exists(b)) << b;
  const std::string ta = read_text(a), tb = read_text(b);
  EXPECT_GT(ta.size(), 50u) << a;
  EXPECT_TRUE(ta == tb) << b << " differs from " << a;
}

// Runs `scene` to the end with a checkpoint written at `every` (once, half
// way), then restarts a copy of the output folder from it, with the files
// written after the checkpoint removed, and compares every output file.
void check_restart_is_bit_identical(const std::string& scene_name,
                                    const std::vector<std::string>& overrides, const char* every,
                                    const std::vector<std::string>& csvs, int snapshots,
                                    int first_after_checkpoint) {
  TempDir tmp;
  const std::string scene = scene_file(scene_name).string();
  const fs::path whole = tmp / "whole", restarted = tmp / "restarted";
  CommandResult r = run_floatsph(
      args({"run", scene, "--out", whole.string(), "--quiet", "--checkpoint-every", every},
           overrides),
      tmp.path(), "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(whole / "checkpoint" / "state.bin"));
  fs::copy(whole, restarted, fs::copy_options::recursive);
  // What the restart must write itself: the tables whole (their rows before
  // the checkpoint come from the checkpoint) and the later snapshots.
  for (const auto& c : csvs) fs::remove(restarted / c);
  fs::remove(restarted / "particles.pvd");
  auto snapshot = [](int k) {
    char name[64];
    std::snprintf(name, sizeof name, "particles_%05d.vtu", k);
    return fs::path("particles") / name;
  };
  for (int k = 0; k < snapshots; ++k) fs::remove(restarted / snapshot(k));
  r = run_floatsph(args({"run", scene, "--restart", restarted.string(), "--quiet"}, overrides),
                   tmp.path(), "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& c : csvs) expect_same_file(whole / c, restarted / c);
  expect_same_file(whole / "particles.pvd", restarted / "particles.pvd");
  for (int k = 0; k < snapshots; ++k) {
    if (k < first_after_checkpoint) {
      EXPECT_FALSE(fs::exists(restarted / snapshot(k)))
          << "the restart began before the checkpoint";
    } else {
      expect_same_file(whole / snapshot(k), restarted / snapshot(k));
    }
  }
  // The bodies moved (heave z, 2D too): the comparison is not one of resting states.
  const Csv bodies = read_csv(whole / "bodies.csv");
  const int z = bodies.column("z");
  ASSERT_GT(bodies.rows.size(), 10u);
  std::size_t per_time = 0;  // rows of one time: one per body
  while (per_time < bodies.rows.size() && bodies.rows[per_time][0] == bodies.rows[0][0]) ++per_time;
  double heave = 0;
  for (std::size_t b = 0; b < per_time; ++b) {
    double lo = 1e30, hi = -1e30;
    for (std::size_t i = b; i < bodies.rows.size(); i += per_time)
      lo = std::min(lo, bodies.rows[i][z]), hi = std::max(hi, bodies.rows[i][z]);
    heave = std::max(heave, hi - lo);
  }
  EXPECT_GT(heave, 1e-4) << "no body moved";
}

TEST(Checkpoint, RestartIn2DWithMooringsIsBitIdentical) {
  // Checkpoint at t = 0.15 s of 0.3 s; snapshots at 0, 0.1, 0.2, 0.3 s.
  check_restart_is_bit_identical("moored_box_2d.yaml", kMoored2d, "0.15",
                                 {"bodies.csv", "probes.csv", "moorings.csv"}, 4, 2);
}

TEST(Checkpoint, RestartIn2DWithLumpedMooringsIsBitIdentical) {
  // The box on two lumped chains beside the paddle: the checkpoint holds
  // every chain node's position and velocity. Checkpoint at t = 0.15 s of 0.3 s.
  check_restart_is_bit_identical("moored_box_lumped_2d.yaml", kMoored2d, "0.15",
                                 {"bodies.csv", "probes.csv", "moorings.csv"}, 4, 2);
}

TEST(Checkpoint, RestartOfALightBodyWithItsLaggedAccelerationIsBitIdentical) {
  // The floating box at 100 kg/m^3 (displaced fluid 10 times its mass):
  // `auto` stabilises it with the memory (coupling.added_mass.memory), whose
  // lagged accelerations the checkpoint holds. Checkpoint at t = 0.15 s.
  std::vector<std::string> light = kMoored2d;
  light.insert(light.end(), {"--set", "bodies[0].density=100"});
  check_restart_is_bit_identical("floating_box_2d.yaml", light, "0.15",
                                 {"bodies.csv", "probes.csv"}, 4, 2);
}

TEST(Checkpoint, RestartIn3DWithABodyIsBitIdentical) {
  // Checkpoint at t = 0.05 s of 0.08 s; snapshots at 0, 0.04, 0.08 s.
  check_restart_is_bit_identical("floating_box_3d.yaml", kFloating3d, "0.05",
                                 {"bodies.csv", "probes.csv"}, 3, 2);
}

TEST(Checkpoint, RestartDuringABodyBodyContactIsBitIdentical) {
  // The two boxes touch from about t = 0.072 s to 0.085 s; the checkpoint at
  // 0.075 s holds Bullet's contact manifolds with their impulses.
  TempDir tmp;
  const std::string scene = scene_file("two_bodies_collide_2d.yaml").string();
  const std::vector<std::string> o = {"--set",         "time.end=0.15", "--set",
                                      "fluid.dp=0.02", "--set",         "output.particles=false"};
  const fs::path whole = tmp / "whole", restarted = tmp / "restarted";
  CommandResult r = run_floatsph(
      args({"run", scene, "--out", whole.string(), "--quiet", "--checkpoint-every", "0.075"}, o),
      tmp.path(), "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::copy(whole, restarted, fs::copy_options::recursive);
  fs::remove(restarted / "bodies.csv");
  fs::remove(restarted / "probes.csv");
  r = run_floatsph(args({"run", scene, "--restart", restarted.string(), "--quiet"}, o), tmp.path(),
                   "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_file(whole / "bodies.csv", restarted / "bodies.csv");
  expect_same_file(whole / "probes.csv", restarted / "probes.csv");
  // They did collide: the left box's vx went from +0.4 m/s to below zero.
  const Csv bodies = read_csv(whole / "bodies.csv");
  const int vx = bodies.column("vx");
  ASSERT_GE(bodies.rows.size(), 4u);  // rows alternate: left, right
  EXPECT_GT(bodies.rows.front()[vx], 0.3);
  EXPECT_LT(bodies.rows[bodies.rows.size() - 2][vx], 0.0);
}

// Starts floatsph as a child process (stdout and stderr to files in dir).
pid_t spawn_floatsph(const std::vector<std::string>& a, const fs::path& dir) {
  std::vector<std::string> all{FLOATSPH_BINARY};
  all.insert(all.end(), a.begin(), a.end());
  std::vector<char*> argv;
  for (auto& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string out = (dir / "spawned_stdout.txt").string(),
                    err = (dir / "spawned_stderr.txt").string();
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

TEST(Checkpoint, SigtermWritesACheckpointAndTheRestartFinishesTheRun) {
  TempDir tmp;
  const std::string scene = scene_file("moored_box_2d.yaml").string();
  const std::vector<std::string> o = {"--set", "time.end=0.3",
                                      "--set", "fluid.dp=0.02",
                                      "--set", "time.output_interval=0.02",
                                      "--set", "output.particles=false"};
  const fs::path whole = tmp / "whole", stopped = tmp / "stopped";
  CommandResult r = run_floatsph(args({"run", scene, "--out", whole.string(), "--quiet"}, o),
                                 tmp.path(), "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const pid_t pid =
      spawn_floatsph(args({"run", scene, "--out", stopped.string(), "--quiet"}, o), tmp.path());
  ASSERT_GT(pid, 0);
  // Stepping has begun once probes.csv holds the rows of t = 0.02 s (it is
  // rewritten at every output time): 4 rows at 0.005 s intervals and more.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::size_t rows = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(stopped / "probes.csv")) rows = read_csv(stopped / "probes.csv").rows.size();
    if (rows >= 4) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GE(rows, 4u) << "the run did not start stepping";
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  const std::string err = read_text(tmp / "spawned_stderr.txt");
  ASSERT_EQ(WEXITSTATUS(status), 143) << err;
  EXPECT_NE(err.find("stopped by SIGTERM"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(stopped / "checkpoint" / "state.bin"));
  EXPECT_NE(read_text(stopped / "summary.json").find("\"interrupted\""), std::string::npos);
  const std::size_t rows_at_stop = read_csv(stopped / "probes.csv").rows.size();
  EXPECT_LT(rows_at_stop, read_csv(whole / "probes.csv").rows.size()) << "stopped too late to test";
  r = run_floatsph(args({"run", scene, "--restart", stopped.string(), "--quiet"}, o), tmp.path(),
                   "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* c : {"bodies.csv", "probes.csv", "moorings.csv"})
    expect_same_file(whole / c, stopped / c);
  EXPECT_NE(read_text(stopped / "summary.json").find("\"ok\""), std::string::npos);
}

TEST(Checkpoint, RefusesACheckpointOfAnotherSceneOrFormatVersion) {
  TempDir tmp;
  const std::string scene = scene_file("moored_box_2d.yaml").string();
  const std::vector<std::string> o = {"--set",         "time.end=0.01", "--set",
                                      "fluid.dp=0.02", "--set",         "output.particles=false"};
  const fs::path run = tmp / "run";
  CommandResult r = run_floatsph(
      args({"run", scene, "--out", run.string(), "--quiet", "--checkpoint-every", "0.005"}, o),
      tmp.path(), "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path file = run / "checkpoint" / "state.bin";
  ASSERT_TRUE(fs::exists(file));
  const std::string good = read_text(file);
  auto restart = [&](const std::string& scene_path, const std::vector<std::string>& more) {
    return run_floatsph(args({"run", scene_path, "--restart", run.string(), "--quiet"}, more),
                        tmp.path(), "OMP_NUM_THREADS=1");
  };
  // Another override: another resolved scene.
  r = restart(scene, args(o, {"--set", "fluid.density=1010"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("written for another scene"), std::string::npos) << r.err;
  // Another scene file.
  r = restart(scene_file("still_water_2d.yaml").string(), {"--set", "time.end=0.01"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("written for another scene"), std::string::npos) << r.err;
  // Another format version (the four bytes after the magic line).
  std::string bad = good;
  const std::uint32_t version = 999;
  std::memcpy(bad.data() + std::strlen("floatsph checkpoint\n"), &version, sizeof version);
  write_text(file, bad);
  r = restart(scene, o);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("checkpoint format version 999, this floatsph reads version 3"),
            std::string::npos)
      << r.err;
  // A damaged (truncated) file.
  write_text(file, good.substr(0, good.size() - 100));
  r = restart(scene, o);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("damaged checkpoint"), std::string::npos) << r.err;
  // A folder without a checkpoint, and --out beside --restart.
  r = run_floatsph(args({"run", scene, "--restart", tmp.path().string(), "--quiet"}, o),
                   tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no checkpoint there"), std::string::npos) << r.err;
  write_text(file, good);
  r = run_floatsph(
      args({"run", scene, "--restart", run.string(), "--out", (tmp / "x").string()}, o),
      tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  // The same scene is accepted, from the run folder or its checkpoint folder.
  r = restart(scene, o);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_floatsph(args({"run", scene, "--restart", (run / "checkpoint").string(), "--quiet"}, o),
                   tmp.path(), "OMP_NUM_THREADS=1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(Checkpoint, EveryOptionTakesSimulatedOrWallSeconds) {
  TempDir tmp;
  const std::string scene = scene_file("moored_box_2d.yaml").string();
  const std::vector<std::string> o = {"--set",         "time.end=0.005", "--set",
                                      "fluid.dp=0.02", "--set",          "output.particles=false"};
  for (const char* bad : {"abc", "0", "-1", "wall:", "wall:0", "1s"}) {
    const CommandResult r = run_floatsph(
        args({"run", scene, "--out", (tmp / "bad").string(), "--checkpoint-every", bad}, o),
        tmp.path());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--checkpoint-every needs"), std::string::npos) << r.err;
  }
  const fs::path wall = tmp / "wall";
  const CommandResult r = run_floatsph(
      args({"run", scene, "--out", wall.string(), "--quiet", "--checkpoint-every", "wall:1e-9"}, o),
      tmp.path(), "OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(wall / "checkpoint" / "state.bin"));
}

}  // namespace
}  // namespace floatsph::integration
