#include "sph/io/json_file.h"

#include <string>

#include "sph/io/atomic_file.h"

namespace floatsph {

void write_json_file(const std::filesystem::path& path, const nlohmann::ordered_json& json) {
  std::string text = json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  text += '\n';
  write_file_atomically(path, text);
}

}  // namespace floatsph
