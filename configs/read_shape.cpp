// A body's shape: its type and the sizes that type takes.
#include "configs/body_sections.h"
#include "configs/box_reader.h"
#include "configs/shape_geometry.h"

namespace floatsph {
namespace {

Real positive(const MapReader& m, std::string_view key) {
  const Field f = m.required(key);
  const Real v = f.real();
  f.require(v > 0, "must be > 0");
  return v;
}

}  // namespace

ShapeConfig read_shape(const Field& field, int dimension) {
  MapReader m(field, {"type", "size", "radius", "breadth", "deadrise_deg", "points", "length"});
  ShapeConfig s;
  const Field type = m.required("type");
  s.type = type.choice<ShapeType>();
  const std::string name(enum_name(s.type));
  const bool two_d =
      s.type == ShapeType::Circle || s.type == ShapeType::Wedge || s.type == ShapeType::Polygon;
  const bool three_d = s.type == ShapeType::Sphere || s.type == ShapeType::Cylinder;
  if (dimension == 2 && three_d)
    type.fail("shape '" + name + "' is 3D only (2D shapes: box, circle, wedge, polygon)");
  if (dimension == 3 && two_d)
    type.fail("shape '" + name + "' is 2D only (3D shapes: box, sphere, cylinder)");

  const std::string why = "a " + name + " shape";
  switch (s.type) {
    case ShapeType::Box: {
      m.only({"type", "size"}, why);
      const Field size = m.required("size");
      s.size = size.point(dimension);
      const bool ok = s.size.x() > 0 && s.size.z() > 0 && (dimension == 2 || s.size.y() > 0);
      size.require(ok, "every side must be > 0");
      break;
    }
    case ShapeType::Circle:
    case ShapeType::Sphere:
      m.only({"type", "radius"}, why);
      s.radius = positive(m, "radius");
      break;
    case ShapeType::Cylinder:
      m.only({"type", "radius", "length"}, why);
      s.radius = positive(m, "radius");
      s.length = positive(m, "length");
      break;
    case ShapeType::Wedge: {
      m.only({"type", "breadth", "deadrise_deg"}, why);
      s.breadth = positive(m, "breadth");
      const Field deadrise = m.required("deadrise_deg");
      s.deadrise_deg = deadrise.real();
      deadrise.require(s.deadrise_deg > 0 && s.deadrise_deg < 90,
                       "must be between 0 and 90 degrees");
      break;
    }
    case ShapeType::Polygon: {
      m.only({"type", "points"}, why);
      const Field points = m.required("points");
      s.points = read_polygon(points);
      points.require(polygon_signed_area(s.points) > 0,
                     "polygon points must go counter-clockwise (x right, z up)");
      break;
    }
  }
  return s;
}

}  // namespace floatsph
