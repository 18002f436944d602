// Builders shared by the option tables (scene_options.cpp,
// entry_options.cpp): the OptionRef of a member and the common rules.
// Internal to configs/.
#pragma once

#include <string>
#include <vector>

#include "configs/scene_options.h"
#include "configs/yaml_reader.h"

namespace floatsph::option_refs {

inline OptionRef ref(Real& v) {
  return &v;
}
inline OptionRef ref(int& v) {
  return &v;
}
inline OptionRef ref(long long& v) {
  return &v;
}
inline OptionRef ref(bool& v) {
  return &v;
}
inline OptionRef ref(Vec3& v) {
  return &v;
}
inline OptionRef ref(std::string& v) {
  return &v;
}
inline OptionRef ref(std::vector<std::string>& v) {
  return &v;
}
template <class E>
OptionRef ref(E& v) {
  ChoiceRef c;
  c.member = &v;
  c.name = [](const void* m) { return enum_name(*static_cast<const E*>(m)); };
  c.read = [](const Field& f, void* m) { *static_cast<E*>(m) = f.choice<E>(); };
  return c;
}

inline constexpr Rule kAny{};
inline constexpr Rule kPositive{[](Real v, const SceneConfig&) { return v > 0; }, "must be > 0"};
inline constexpr Rule kNonNegative{[](Real v, const SceneConfig&) { return v >= 0; },
                                   "must be >= 0"};
inline constexpr Rule kAtLeastOne{[](Real v, const SceneConfig&) { return v >= 1; },
                                  "must be >= 1"};

}  // namespace floatsph::option_refs
