#include "configs/box_reader.h"

#include <cmath>

#include "configs/shape_geometry.h"

namespace floatsph {

void check_box(const Field& min_field, const Field& max_field, const Vec3& min, const Vec3& max,
               int dimension) {
  for (int axis = 0; axis < 3; ++axis) {
    if (dimension == 2 && axis == 1) continue;
    if (!(max[axis] > min[axis])) {
      max_field.fail("must be above min in every coordinate (min " + min_field.shown() + ", max " +
                     max_field.shown() + ")");
    }
  }
}

void read_box(const MapReader& m, int dimension, Vec3& min, Vec3& max) {
  const Field min_field = m.required("min");
  const Field max_field = m.required("max");
  min = min_field.point(dimension);
  max = max_field.point(dimension);
  check_box(min_field, max_field, min, max, dimension);
}

std::vector<Vec3> read_polygon(const Field& field) {
  std::vector<Vec3> points;
  std::optional<Field> list;
  if (field.is_map()) {
    MapReader m(field, {"points"});
    list = m.required("points");
  } else {
    list = field;
  }
  points = list->points(2);
  list->require(points.size() >= 3, "a polygon needs at least 3 points");
  Real extent = 0;
  for (const auto& p : points) extent = std::max(extent, (p - points.front()).norm());
  list->require(std::abs(polygon_signed_area(points)) > 1e-12 * extent * extent,
                "a polygon needs a non-zero area");
  return points;
}

}  // namespace floatsph
