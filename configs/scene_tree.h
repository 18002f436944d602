// SceneConfig -> an ordered JSON tree with the YAML key names, for the writers.
#pragma once

#include <nlohmann/json.hpp>

#include "configs/scene_config.h"

namespace floatsph {

// Keys keep the order they are added in.
using SceneJson = nlohmann::ordered_json;

enum class TreeMode {
  // Everything, derived values included (sound_speed_auto, coefh,
  // smoothing_length, both mass and density, the quaternion, the source).
  Resolved,
  // Only keys load_scene accepts, so the text loads back to the same scene.
  Reloadable,
};

SceneJson scene_tree(const SceneConfig& scene, TreeMode mode);

}  // namespace floatsph
