// Small builders shared by scene_tree*.cpp. Internal to configs/.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "configs/out_value.h"
#include "configs/scene_config.h"

namespace floatsph::tree {

struct Ctx {
  int dim;
  bool resolved;  // TreeMode::Resolved
};

inline OutValue num(Real v) {
  return OutValue::number(v);
}
inline OutValue txt(std::string_view v) {
  return OutValue::text(std::string(v));
}
inline OutValue flag(bool v) {
  return OutValue::boolean(v);
}
inline OutValue count(long long v) {
  return OutValue::integer(v);
}

template <class E>
OutValue choice(E v) {
  return txt(enum_name(v));
}

// [x, z] in 2D, [x, y, z] in 3D.
inline OutValue vec(const Vec3& v, const Ctx& c) {
  OutValue out = OutValue::list();
  out.push(num(v.x()));
  if (c.dim == 3) out.push(num(v.y()));
  out.push(num(v.z()));
  return out;
}

inline OutValue vec3(const Vec3& v) {
  return OutValue::list().push(num(v.x())).push(num(v.y())).push(num(v.z()));
}

inline OutValue points(const std::vector<Vec3>& pts, const Ctx& c) {
  OutValue out = OutValue::list();
  for (const auto& p : pts) out.push(vec(p, c));
  return out;
}

// 2D: the counter-clockwise rate w of (0, -w, 0); 3D: the vector.
inline OutValue angular(const Vec3& w, const Ctx& c) {
  return c.dim == 2 ? num(-w.y()) : vec3(w);
}

OutValue bodies_tree(const SceneConfig& scene, const Ctx& c);
OutValue moorings_tree(const SceneConfig& scene, const Ctx& c);
OutValue joints_tree(const SceneConfig& scene, const Ctx& c);

}  // namespace floatsph::tree
