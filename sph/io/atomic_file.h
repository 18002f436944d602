// Whole-file writes that never leave a partly written file behind.
#pragma once

#include <filesystem>
#include <string_view>

namespace floatsph {

// Writes `content` to a temporary file next to `path` (named
// ".NAME.tmp.PID.N"), flushes and fsyncs it, then renames it over `path`.
// A reader (or a crash) sees either the old file or the new one, never a mix.
// Throws std::runtime_error naming the path and the system error on failure;
// the temporary file is removed in that case.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace floatsph
