// Command-line choices of one run that are not part of the scene (parsed by
// add_run_options in coupling/command_line.cpp, one line per option).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace floatsph {

struct RunOptions {
  std::filesystem::path scene_file;
  std::vector<std::string> overrides;  // --set key.path=value
  std::filesystem::path out_dir;       // --out (default out/<scene name>)
  int threads = 0;                     // --threads (0: OpenMP default)
  bool force = false;                  // --force: overwrite a non-empty output folder
  bool quiet = false;                  // --quiet: no progress output
  // --checkpoint-every SECONDS (simulated) or wall:SECONDS: a checkpoint in
  // OUT/checkpoint/ that often (0: none; SIGINT/SIGTERM always write one).
  double checkpoint_every = 0;
  double checkpoint_every_wall = 0;
  std::filesystem::path restart_dir;  // --restart DIR: continue that run's checkpoint
};

}  // namespace floatsph
