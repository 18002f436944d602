// Reading the keys of the option table (configs/scene_options.h). Internal
// to configs/.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "configs/scene_config.h"
#include "configs/yaml_reader.h"

namespace floatsph {

// Reads the Group row `key` (a section such as "scheme", or a nested map such
// as "scheme.viscosity") from `field` into `scene`: its short form, its keys
// (unknown ones refused), each value's type and rule, the defaults of absent
// keys that have a `fill`, required maps, each map's `check`. Points are read
// with scene.dimension numbers. Members of absent keys keep their value;
// Custom keys are left to the caller.
void read_options(const Field& field, std::string_view key, SceneConfig& scene);

// The keys of the Group row `key`, for a MapReader over the same map.
std::vector<std::string> option_keys(std::string_view key);

}  // namespace floatsph
