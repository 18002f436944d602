// Warnings for a valid scene that is outside the range the stress suite
// (tools/stress.py, docs/stability/STABILITY.md) found stable or accurate:
// the run goes ahead, and `run` and `check` print each one (and summary.json
// lists them) so that a user knows why a run may fail or drift.
#pragma once

#include <string>
#include <vector>

#include "configs/scene_config.h"
#include "configs/source_map.h"

namespace floatsph {

// Largest CFL coefficient the stress suite ran stable with both presets.
inline constexpr Real kLargestStableCfl = 0.5;
// Smallest c0 over the fastest driven flow that stays within about 1 % density.
inline constexpr Real kAccurateSoundSpeedRatio = 10;

// "FILE:LINE: KEY: why" lines, empty when the scene is inside the range.
std::vector<std::string> scene_warnings(const SceneConfig& scene, const SourceMap& source);

}  // namespace floatsph
