// Writing a resolved scene back out.
#pragma once

#include <string>

#include "configs/scene_config.h"
#include "configs/scene_tree.h"

namespace floatsph {

// The fully resolved scene as a JSON object (every default filled, the
// preset expanded, h_over_dp resolved, plus derived values:
// fluid.sound_speed_auto, scheme.coefh, scheme.smoothing_length, each body's
// mass and density, orientation quaternion; source_file and overrides).
// This is the "scene" object of summary.json.
SceneJson scene_json(const SceneConfig& scene);
// The same, as indented JSON text.
std::string scene_to_json(const SceneConfig& scene);

// The resolved scene as YAML that load_scene reads back to the same scene.
std::string scene_to_yaml(const SceneConfig& scene);

}  // namespace floatsph
