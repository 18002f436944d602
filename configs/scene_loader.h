// Reading a scene: YAML file -> --set overrides -> SceneConfig, every
// default filled in and every check made that needs no particles.
#pragma once

#include <string>
#include <vector>

#include "configs/config_error.h"
#include "configs/scene_config.h"

namespace floatsph {

// Reads the scene file at `path`, applies `overrides` ("key.path=value",
// value read as YAML; "a.b[0].c" or "a.b.0.c" for list entries) and returns
// the resolved scene. Throws ConfigError ("FILE:LINE: KEY: what is wrong")
// for a missing or malformed file, unknown keys (with the nearest valid key
// suggested), wrong types, values out of range and inconsistent scenes.
SceneConfig load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from YAML text; `source_name` stands for the file in messages.
SceneConfig load_scene_from_string(const std::string& yaml_text,
                                   const std::vector<std::string>& overrides = {},
                                   const std::string& source_name = "<scene>");

}  // namespace floatsph
