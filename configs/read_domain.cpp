// The domain section: the tank box, 2D polyline walls, the escape margin.
#include "configs/read_options.h"
#include "configs/scene_sections.h"

namespace floatsph {
namespace {

int read_layers(const MapReader& m) {
  auto f = m.find("layers");
  if (!f) return 0;
  const int layers = f->integer();
  f->require(layers >= 0 && layers <= 20, "must be between 0 (auto) and 20");
  return layers;
}

WallConfig read_wall(const Field& field) {
  WallConfig w;
  std::optional<Field> points;
  if (field.is_map()) {
    MapReader m(field, {"points", "closed", "layers"});
    points = m.required("points");
    w.closed = m.boolean("closed", false);
    w.layers = read_layers(m);
  } else {
    points = field;
  }
  w.points = points->points(2);
  points->require(w.points.size() >= 2, "a wall needs at least 2 points");
  return w;
}

}  // namespace

DomainConfig read_domain(const Field& field, int dimension) {
  // The keys, and tank, bounds_margin: configs/scene_options.cpp; walls below.
  SceneConfig scene;
  scene.dimension = dimension;
  read_options(field, "domain", scene);
  DomainConfig d = scene.domain;
  const MapReader m(field, option_keys("domain"));
  if (auto f = m.find("walls")) {
    if (dimension != 2) f->fail("polyline walls are 2D only");
    for (const auto& item : f->items()) d.walls.push_back(read_wall(item));
  }
  return d;
}

}  // namespace floatsph
