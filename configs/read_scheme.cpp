// The scheme section: the preset first, then every explicit key over it
// (the keys: configs/scene_options.cpp).
#include "configs/read_options.h"
#include "configs/scene_sections.h"
#include "configs/scheme_presets.h"

namespace floatsph {

SchemeConfig read_scheme(const std::optional<Field>& field, int dimension) {
  SceneConfig scene;
  scene.dimension = dimension;
  Preset preset = Preset::Modern;
  if (field && field->is_scalar()) {
    preset = field->choice<Preset>();
  } else if (field && field->is_map() && field->node()["preset"]) {
    // The preset picks the defaults the other keys override.
    preset =
        Field(field->node()["preset"], field->path() + ".preset", field->source()).choice<Preset>();
  }
  scene.scheme = scheme_preset(preset, dimension);
  if (field) read_options(*field, "scheme", scene);
  return scene.scheme;
}

}  // namespace floatsph
