// The domain section: the tank box, 2D polyline walls, the escape margin.
#include "configs/box_reader.h"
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
  MapReader m(field, {"tank", "walls", "bounds_margin"});
  DomainConfig d;
  MapReader tank(m.required("tank"), {"min", "max", "open_top", "layers"});
  read_box(tank, dimension, d.tank.min, d.tank.max);
  d.tank.open_top = tank.boolean("open_top", false);
  d.tank.layers = read_layers(tank);

  if (auto f = m.find("walls")) {
    if (dimension != 2) f->fail("polyline walls are 2D only");
    for (const auto& item : f->items()) d.walls.push_back(read_wall(item));
  }
  if (auto f = m.find("bounds_margin")) {
    d.bounds_margin = f->real();
    f->require(d.bounds_margin > 0, "must be > 0");
  }
  return d;
}

}  // namespace floatsph
