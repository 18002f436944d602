#include "configs/scene_writer.h"

#include "configs/scene_tree.h"

namespace floatsph {

std::string scene_to_json(const SceneConfig& scene) {
  return scene_tree(scene, TreeMode::Resolved).to_json();
}

std::string scene_to_yaml(const SceneConfig& scene) {
  return scene_tree(scene, TreeMode::Reloadable).to_yaml();
}

}  // namespace floatsph
