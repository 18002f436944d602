// The output section (the keys: configs/scene_options.cpp).
#include "configs/read_options.h"
#include "configs/scene_sections.h"

namespace floatsph {

OutputConfig read_output(const Field& field) {
  SceneConfig scene;
  read_options(field, "output", scene);
  return scene.output;
}

}  // namespace floatsph
