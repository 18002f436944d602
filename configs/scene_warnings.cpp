#include "configs/scene_warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "configs/scene_resolve.h"
#include "sph/lattice.h"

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
  if (s.waves.enabled || !s.damping_zones.empty()) {
    // The fluid lattice (origin on the tank floor) fills a box with whole
    // layers of dp: the water stands a whole number of dp deep. A wave
    // scene's theory and analyses take waves.depth as given.
    const Real dp = s.fluid.dp, floor = s.domain.tank.min[2];
    Real filled = -1, top = -1;
    for (const FluidBlock& b : s.fluid.blocks) {
      if (b.kind != FluidBlockKind::Box) continue;
      filled = std::max(filled, lattice_filled_top(floor, dp, b.max[2]) - floor);
      top = std::max(top, b.max[2] - floor);
    }
    const Real given = s.waves.enabled ? s.waves.depth : top;
    if (filled > 0 && std::abs(filled - given) > 0.01 * dp) {
      const std::string key = s.waves.enabled ? "waves.depth" : "fluid.blocks";
      out.push_back(where(source, key) + (s.waves.enabled ? "" : "the highest top, ") + num(given) +
                    " m above the floor, but the fluid stands " + num(filled) + " m deep (" +
                    num(std::round(filled / dp)) + " layers of dp = " + num(dp) + " m): " +
                    (s.waves.enabled ? "the paddle's stroke and the wave analyses take waves.depth"
                                     : "the block's top is not the still-water level") +
                    "; make the depth a whole number of dp");
    }
  }
  return out;
}

}  // namespace floatsph
