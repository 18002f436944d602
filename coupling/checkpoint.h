// The checkpoint file of a run, OUT/checkpoint/state.bin: a magic line, the
// format version, the run's dimension and resolved scene (scene_to_json),
// then the saved state as opaque bytes (Simulation writes and reads them).
// It is written whole (temporary file, then rename), so a crash leaves the
// previous checkpoint or the new one, never a mix.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "coupling/run_options.h"

namespace floatsph {

// Raised for a checkpoint that cannot be used (missing, of another format
// version, another scene, or damaged): the command exits with 2.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bumped whenever the saved state changes layout.
inline constexpr std::uint32_t kCheckpointFormatVersion = 3;  // 2: outflow counts, list positions; 3: lagged body accelerations

// OUT/checkpoint/state.bin.
std::filesystem::path checkpoint_file(const std::filesystem::path& out_dir);

// `--restart DIR`: DIR is a run's output folder or its checkpoint folder.
struct CheckpointLocation {
  std::filesystem::path out_dir;  // where the restarted run writes
  std::filesystem::path file;     // the checkpoint file
};
CheckpointLocation locate_checkpoint(const std::filesystem::path& dir);

void write_checkpoint_file(const std::filesystem::path& file, std::string_view scene_json,
                           int dimension, std::string_view state);

// The state bytes of `file`, after checking the format version and that it
// was written for this scene and dimension (else CheckpointError).
std::string read_checkpoint_file(const std::filesystem::path& file, std::string_view scene_json,
                                 int dimension);

// --checkpoint-every: "SECONDS" of simulated time or "wall:SECONDS" of wall
// time, positive. Sets o.checkpoint_every or o.checkpoint_every_wall;
// false for anything else.
bool parse_checkpoint_every(std::string_view text, RunOptions& o);

}  // namespace floatsph
