// SceneConfig -> OutValue tree with the YAML key names, for the writers.
#pragma once

#include "configs/out_value.h"
#include "configs/scene_config.h"

namespace floatsph {

enum class TreeMode {
  // Everything, derived values included (sound_speed_auto, coefh,
  // smoothing_length, both mass and density, the quaternion, the source).
  Resolved,
  // Only keys load_scene accepts, so the text loads back to the same scene.
  Reloadable,
};

OutValue scene_tree(const SceneConfig& scene, TreeMode mode);

}  // namespace floatsph
