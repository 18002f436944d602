// JSON output files (summary.json): nlohmann::ordered_json keeps the order
// in which keys were set; numbers are written in their shortest round-trip
// form, NaN and infinities as null.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace floatsph {

// `json` with two-space indents and a final newline, written whole with
// write_file_atomically. Invalid UTF-8 in a string is written as U+FFFD.
void write_json_file(const std::filesystem::path& path, const nlohmann::ordered_json& json);

}  // namespace floatsph
