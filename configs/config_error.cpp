#include "configs/config_error.h"

#include <utility>

namespace floatsph {
namespace {

std::string compose(const std::string& file, int line, const std::string& key,
                    const std::string& detail, bool name_key, bool from_override) {
  std::string out = file.empty() ? std::string("<scene>") : file;
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(": ");
  if (from_override) out.append("--set ");
  if (name_key && !key.empty()) out.append(key).append(": ");
  out.append(detail);
  return out;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, std::string detail,
                         bool name_key, bool from_override)
    : std::runtime_error(compose(file, line, key, detail, name_key, from_override)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      detail_(std::move(detail)) {}

}  // namespace floatsph
