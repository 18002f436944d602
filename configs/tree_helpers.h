// Small builders shared by scene_tree*.cpp. Internal to configs/.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "configs/entry_options.h"
#include "configs/scene_config.h"
#include "configs/scene_tree.h"

namespace floatsph::tree {

struct Ctx {
  int dim;
  bool resolved;  // TreeMode::Resolved
};

// A finite number (no "-0"); null otherwise.
inline SceneJson num(Real v) {
  if (!std::isfinite(v)) return nullptr;
  return v == 0 ? 0.0 : v;
}
inline SceneJson txt(std::string_view v) {
  return std::string(v);
}

template <class E>
SceneJson choice(E v) {
  return txt(enum_name(v));
}

// [x, z] in 2D, [x, y, z] in 3D.
inline SceneJson vec(const Vec3& v, const Ctx& c) {
  SceneJson out = SceneJson::array();
  out.push_back(num(v.x()));
  if (c.dim == 3) out.push_back(num(v.y()));
  out.push_back(num(v.z()));
  return out;
}

inline SceneJson vec3(const Vec3& v) {
  return SceneJson::array({num(v.x()), num(v.y()), num(v.z())});
}

inline SceneJson points(const std::vector<Vec3>& pts, const Ctx& c) {
  SceneJson out = SceneJson::array();
  for (const auto& p : pts) out.push_back(vec(p, c));
  return out;
}

// 2D: the counter-clockwise rate w of (0, -w, 0); 3D: the vector.
inline SceneJson angular(const Vec3& w, const Ctx& c) {
  return c.dim == 2 ? num(-w.y()) : vec3(w);
}

SceneJson bodies_tree(const SceneConfig& scene, const Ctx& c);
SceneJson moorings_tree(const SceneConfig& scene, const Ctx& c);
SceneJson joints_tree(const SceneConfig& scene, const Ctx& c);
// One entry of a list section from its entry table (configs/entry_options.h):
// the rows that apply to it, in order; `custom` writes the Custom rows (by
// name) into the map.
template <class Entry>
SceneJson entry_tree(const EntryTable<Entry>& table, const Entry& entry, const SceneConfig& scene,
                     const Ctx& c,
                     const std::function<void(std::string_view name, SceneJson& map)>& custom);
// The Group row `key` of the option table (configs/scene_options.h);
// `custom` writes the Custom rows (by name) into the map.
SceneJson options_tree(
    const SceneConfig& scene, std::string_view key, const Ctx& c,
    const std::function<void(std::string_view name, SceneJson& map)>& custom = {});

}  // namespace floatsph::tree
