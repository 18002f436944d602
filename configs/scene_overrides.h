// --set overrides: "key.path=value" applied to the YAML tree before it is
// read. Internal to configs/.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace floatsph {

// One step of a key path: a map key or a list index.
struct KeyStep {
  std::string key;
  bool is_index = false;
  std::size_t index = 0;
};

// "fluid.blocks[0].box.max" or "fluid.blocks.0.box.max" -> steps. A numeric
// dotted step is kept as a key with is_index set, so that it can still name
// a map key when the node there is a map.
std::vector<KeyStep> parse_key_path(const std::string& path, const std::string& file);

// Applies each "key.path=value" (value parsed as YAML) to `root`, creating
// missing maps on the way. The values written carry no source mark, which is
// how errors later know to say "--set". Unknown keys are caught when the tree
// is read. Fails with ConfigError on a malformed override, an index out of
// range, or a path through a value that is not a map or a list.
void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides,
                     const std::string& file);

}  // namespace floatsph
