// floatsph command line: run, check and benchmark.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "coupling/benchmark.h"
#include "coupling/checkpoint.h"
#include "coupling/run_options.h"
#include "coupling/simulation.h"

namespace {

const char* kUsage =
    "usage:\n"
    "  floatsph run SCENE.yaml [--out DIR] [--set key.path=value ...] [--threads N] [--force] [--quiet]\n"
    "               [--checkpoint-every SECONDS|wall:SECONDS] [--restart DIR]\n"
    "  floatsph check SCENE.yaml [--set key.path=value ...]\n"
    "  floatsph benchmark [--sizes 10000,40000,160000] [--threads 1,2] [--steps N]\n"
    "  floatsph benchmark --accuracy [--dps 0.02,0.01] [--threads N] [--reference FILE.csv]\n"
    "  floatsph --help\n";

int usage_error(const std::string& what) {
  std::fprintf(stderr, "floatsph: %s\n%s", what.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("no command given");
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::printf("%s", kUsage);
    return 0;
  }
  if (cmd == "benchmark") return floatsph::run_benchmark_cli(argc - 2, argv + 2);
  if (cmd != "run" && cmd != "check") return usage_error("unknown command '" + cmd + "'");
  floatsph::RunOptions o;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)name;
      return argv[++i];
    };
    if (a == "--out" && cmd == "run") {
      const char* v = value("--out");
      if (!v) return usage_error("--out needs a folder");
      o.out_dir = v;
    } else if (a == "--set") {
      const char* v = value("--set");
      if (!v || !std::strchr(v, '=')) return usage_error("--set needs key.path=value");
      o.overrides.push_back(v);
    } else if (a.rfind("--set=", 0) == 0) {
      o.overrides.push_back(a.substr(6));
    } else if (a == "--threads" && cmd == "run") {
      const char* v = value("--threads");
      char* end = nullptr;
      const long n = v ? std::strtol(v, &end, 10) : 0;
      if (!v || *end != '\0' || n < 1) return usage_error("--threads needs a positive integer");
      o.threads = static_cast<int>(n);
    } else if (a == "--force" && cmd == "run") {
      o.force = true;
    } else if (a == "--quiet" && cmd == "run") {
      o.quiet = true;
    } else if (a == "--checkpoint-every" && cmd == "run") {
      const char* v = value("--checkpoint-every");
      if (!v || !floatsph::parse_checkpoint_every(v, o))
        return usage_error(
            "--checkpoint-every needs SECONDS (simulated) or wall:SECONDS, positive");
    } else if (a == "--restart" && cmd == "run") {
      const char* v = value("--restart");
      if (!v) return usage_error("--restart needs the folder of a checkpointed run");
      o.restart_dir = v;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option '" + a + "' for " + cmd);
    } else if (o.scene_file.empty()) {
      o.scene_file = a;
    } else {
      return usage_error("more than one scene file given");
    }
  }
  if (o.scene_file.empty()) return usage_error("no scene file given");
  return cmd == "run" ? floatsph::run_scene(o) : floatsph::check_scene(o);
}
