#include "coupling/checkpoint.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>

#include "sph/io/atomic_file.h"
#include "sph/io/binary_stream.h"

namespace floatsph {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic = "floatsph checkpoint\n";

}  // namespace

fs::path checkpoint_file(const fs::path& out_dir) {
  return out_dir / "checkpoint" / "state.bin";
}

CheckpointLocation locate_checkpoint(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_regular_file(checkpoint_file(dir), ec)) return {dir, checkpoint_file(dir)};
  if (fs::is_regular_file(dir / "state.bin", ec)) {
    const fs::path out = dir.has_filename() ? dir.parent_path() : dir.parent_path().parent_path();
    return {out.empty() ? fs::path(".") : out, dir / "state.bin"};
  }
  throw CheckpointError("--restart " + dir.string() + ": no checkpoint there (expected " +
                        checkpoint_file(dir).string() +
                        ", written by --checkpoint-every or on SIGINT/SIGTERM)");
}

void write_checkpoint_file(const fs::path& file, std::string_view scene_json, int dimension,
                           std::string_view state) {
  BinaryWriter w;
  w.put<std::uint32_t>(kCheckpointFormatVersion);
  w.put<std::int32_t>(dimension);
  w.put_string(scene_json);
  w.put_string(state);
  std::string bytes(kMagic);
  bytes += w.bytes();
  fs::create_directories(file.parent_path());
  write_file_atomically(file, bytes);
}

std::string read_checkpoint_file(const fs::path& file, std::string_view scene_json, int dimension) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(file.string() + ": cannot be read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string where = file.string() + ": ";
  if (bytes.compare(0, kMagic.size(), kMagic) != 0)
    throw CheckpointError(where + "not a floatsph checkpoint");
  try {
    BinaryReader r(std::string_view(bytes).substr(kMagic.size()));
    const std::uint32_t version = r.get<std::uint32_t>();
    if (version != kCheckpointFormatVersion)
      throw CheckpointError(where + "checkpoint format version " + std::to_string(version) +
                            ", this floatsph reads version " +
                            std::to_string(kCheckpointFormatVersion));
    const int dim = r.get<std::int32_t>();
    const std::string saved_scene = r.get_string();
    if (dim != dimension || saved_scene != scene_json)
      throw CheckpointError(where +
                            "written for another scene: the scene file with its --set "
                            "overrides must resolve to the scene of the checkpointed run "
                            "(see that run's summary.json, key \"scene\")");
    std::string state = r.get_string();
    if (!r.at_end()) throw BinaryFormatError("trailing bytes");
    return state;
  } catch (const BinaryFormatError& e) {
    throw CheckpointError(where + "damaged checkpoint (" + e.what() + ")");
  }
}

bool parse_checkpoint_every(std::string_view text, RunOptions& o) {
  const bool wall = text.substr(0, 5) == "wall:";
  if (wall) text.remove_prefix(5);
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !(v > 0) || !std::isfinite(v))
    return false;
  (wall ? o.checkpoint_every_wall : o.checkpoint_every) = v;
  return true;
}

}  // namespace floatsph
