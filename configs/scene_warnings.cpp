#include "configs/scene_warnings.h"

#include <cstdio>

#include "configs/scene_resolve.h"

namespace floatsph {
namespace {

std::string where(const SourceMap& source, const std::string& key) {
  const int line = source.line_of(key);
  std::string s = source.file();
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + key + ": ";
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace

std::vector<std::string> scene_warnings(const SceneConfig& s, const SourceMap& source) {
  std::vector<std::string> out;
  if (s.scheme.cfl > kLargestStableCfl) {
    out.push_back(where(source, "scheme.cfl") + num(s.scheme.cfl) + " is above " +
                  num(kLargestStableCfl) +
                  ", the largest CFL the stress suite ran stable (docs/stability/STABILITY.md); "
                  "the defaults use 0.2");
  }
  const Real flow = largest_driven_flow_speed(s);
  if (!s.fluid.sound_speed_auto && flow > 0 &&
      s.fluid.sound_speed < kAccurateSoundSpeedRatio * flow) {
    out.push_back(where(source, "fluid.sound_speed") + num(s.fluid.sound_speed) + " m/s is " +
                  num(s.fluid.sound_speed / flow) +
                  " times the fastest flow the scene starts with or drives (" + num(flow) +
                  " m/s, a wedge's spray root counted): below 10 times, the density varies by "
                  "more than about 1 % and the forces depend on c0; auto gives " +
                  num(derive_sound_speed(s)) + " m/s");
  }
  return out;
}

}  // namespace floatsph
