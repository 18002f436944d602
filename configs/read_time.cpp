// The time section (the keys: configs/scene_options.cpp).
#include "configs/read_options.h"
#include "configs/scene_sections.h"

namespace floatsph {

TimeConfig read_time(const Field& field) {
  SceneConfig scene;
  read_options(field, "time", scene);
  return scene.time;
}

}  // namespace floatsph
