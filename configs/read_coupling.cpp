// The coupling and collisions sections (the keys: configs/scene_options.cpp).
#include "configs/read_options.h"
#include "configs/scene_sections.h"

namespace floatsph {

CouplingConfig read_coupling(const Field& field, const CouplingConfig& defaults) {
  SceneConfig scene;
  scene.coupling = defaults;
  read_options(field, "coupling", scene);
  return scene.coupling;
}

CollisionsConfig read_collisions(const Field& field) {
  SceneConfig scene;
  read_options(field, "collisions", scene);
  return scene.collisions;
}

}  // namespace floatsph
