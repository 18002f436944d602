// ConfigError: a bad scene, with the file, line and key path it is about.
#pragma once

#include <stdexcept>
#include <string>

namespace floatsph {

class ConfigError : public std::runtime_error {
 public:
  // The message reads "FILE:LINE: KEY: DETAIL" (without ":LINE" when line is
  // 0, without "KEY: " when key is empty or name_key is false). A line of 0
  // on a key that a --set override wrote reads "FILE: --set KEY: DETAIL".
  ConfigError(std::string file, int line, std::string key, std::string detail, bool name_key = true,
              bool from_override = false);

  const std::string& file() const { return file_; }
  int line() const { return line_; }               // 1-based; 0 when unknown
  const std::string& key() const { return key_; }  // e.g. "fluid.blocks[0].box.max"
  const std::string& detail() const { return detail_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string detail_;
};

}  // namespace floatsph
