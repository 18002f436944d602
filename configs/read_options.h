// Reading the keys of the option table (configs/scene_options.h). Internal
// to configs/.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "configs/entry_options.h"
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

// The keys of one entry of a list section, for its MapReader.
template <class Entry>
std::vector<std::string> entry_keys(const EntryTable<Entry>& table);

// Reads the rows of `table` from one entry's map `m` into `entry`, in row
// order: each value's type and rule, required keys; at the first row with an
// `applies`, the keys of rows that do not apply are refused ("key 'k2' does not apply to a
// linear mooring (it takes: ...)"); a Custom row calls `custom(name)` at its
// place. Members of absent Value keys keep their initialiser.
template <class Entry>
void read_entry_options(const MapReader& m, const EntryTable<Entry>& table,
                        const SceneConfig& scene, Entry& entry,
                        const std::function<void(std::string_view name)>& custom);

}  // namespace floatsph
