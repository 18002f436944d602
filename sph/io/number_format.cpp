#include "sph/io/number_format.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace floatsph {

void append_double(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  char buffer[32];  // the shortest round-trip form of a double needs at most 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (result.ec != std::errc()) {
    out += "nan";  // cannot happen with this buffer size
    return;
  }
  out.append(buffer, result.ptr);
}

std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

}  // namespace floatsph
