// The scene's option table: every key of the time, fluid, domain, scheme,
// output, coupling and collisions sections declared once (key, member, range, one-line doc), in
// reading and writing order. The YAML reader (read_options.h), the resolved
// scene of summary.json (scene_writer.h) and the README check
// (tests/configs/readme_keys_test.cpp) all walk it. Defaults are the members'
// initialisers, the preset's (scheme_presets.h) or a row's `fill`.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "configs/scene_config.h"

namespace floatsph {

class Field;      // configs/yaml_reader.h
class MapReader;  // configs/yaml_reader.h

// A member of a closed choice (an enum with EnumNames), type-erased.
struct ChoiceRef {
  void* member = nullptr;
  std::string_view (*name)(const void* member) = nullptr;  // the YAML spelling
  void (*read)(const Field& field, void* member) = nullptr;
};

// Vec3*: a point, read as a list of `dimension` numbers ([x, z] in 2D) and
// written back the same way; std::string*: a text (a body's name);
// std::vector<std::string>*: a list of names, each from the row's `names` and
// at most once.
using OptionRef = std::variant<Real*, int*, long long*, bool*, ChoiceRef, Vec3*, std::string*,
                               std::vector<std::string>*>;

// The allowed values of a number and the rule a failure states
// ("must be > 0"); "{dim}" in the text stands for the dimension.
struct Rule {
  bool (*ok)(Real value, const SceneConfig& scene) = nullptr;  // nullptr: any value
  std::string_view text;
};

enum class OptionKind {
  Group,     // a map of the rows below it (`viscosity`, or a whole section)
  Value,     // a key with a default
  Required,  // a key without one
  Alias,     // another spelling of a Value, scaled (`coefh`); resolved scene only
  Derived,   // not a key: a derived value written to the resolved scene only
  Custom,    // a key its section reads and writes itself (fluid.blocks, domain.walls)
};

// What a lone scalar stands for where a Group's map is expected.
enum class ShortForm {
  None,      // a map only
  FirstKey,  // `viscosity: laminar` is `viscosity: {model: laminar}`
  Switch,    // `xsph: true`; a map without `enabled` turns it on
};

struct SceneOption {
  OptionKind kind = OptionKind::Value;
  std::string_view key;  // full path, "scheme.viscosity.alpha"
  std::string_view doc;  // one line, as in the README
  // Value, Required, Alias: the member it sets.
  OptionRef (*at)(SceneConfig& scene) = nullptr;
  Rule rule;
  // Group: its short form; whether the map must be present (domain.tank); a
  // check across its keys once they are read (tank.max above tank.min).
  ShortForm form = ShortForm::None;
  bool required = false;
  void (*check)(const MapReader& map, const SceneConfig& scene) = nullptr;
  // A list of names: the allowed ones, and what one is called in the message
  // for a name given twice ("field 'mass' is listed twice").
  const std::vector<std::string>* names = nullptr;
  std::string_view name_noun;
  // Value: the default when absent, from keys read before it (time.output_interval).
  void (*fill)(SceneConfig& scene) = nullptr;
  // Alias: member = value * scale; exclusive with the key `exclusive_with` (same map).
  Real (*scale)(const SceneConfig& scene) = nullptr;
  std::string_view exclusive_with;
  // Derived: the value.
  Real (*derived)(const SceneConfig& scene) = nullptr;
};

// Every declared option, sections in scene order, rows in reading order.
const std::vector<SceneOption>& scene_options();

// The rows directly under `prefix` ("scheme" -> scheme.kernel, scheme.viscosity, ...).
std::vector<const SceneOption*> child_options(std::string_view prefix);
// The row of `key`, or nullptr.
const SceneOption* find_option(std::string_view key);

// "alpha" for "scheme.viscosity.alpha".
std::string_view option_name(const SceneOption& row);
// The rule's text with "{dim}" replaced.
std::string rule_text(const Rule& rule, const SceneConfig& scene);

}  // namespace floatsph
