#include "coupling/body_description_from_config.h"

#include <stdexcept>

#include "configs/config_error.h"
#include "sph/lattice.h"

namespace floatsph {
namespace {

Shape shape_from(const ShapeConfig& c, int dim) {
  switch (c.type) {
    case ShapeType::Box:
      return dim == 2 ? Shape::box_2d(c.size[0], c.size[2]) : Shape::box_3d(c.size);
    case ShapeType::Circle:
      return Shape::circle_2d(c.radius);
    case ShapeType::Wedge:
      return Shape::wedge_2d(c.breadth, c.deadrise_deg);
    case ShapeType::Polygon: {
      Polygon2 poly;
      for (const auto& p : c.points) poly.push_back(Vec<2>(p[0], p[2]));
      return Shape::polygon_2d(poly);
    }
    case ShapeType::Sphere:
      return Shape::sphere(c.radius);
    case ShapeType::Cylinder:
      return Shape::cylinder(c.radius, c.length);
  }
  return Shape();
}

PrescribedMotion motion_from(const BodyConfig& b) {
  const auto& p = b.prescribed;
  switch (p.type) {
    case PrescribedKind::ConstantVelocity:
      return PrescribedMotion::constant_velocity(b.velocity, b.angular_velocity);
    case PrescribedKind::Sinusoid:
      return PrescribedMotion::sinusoid(p.amplitude, p.period, p.phase, b.angular_velocity, p.ramp);
    case PrescribedKind::VelocityTable: {
      std::vector<Real> t;
      std::vector<Vec3> v;
      for (const auto& row : p.table) t.push_back(row.t), v.push_back(row.velocity);
      return PrescribedMotion::velocity_table(t, v, b.angular_velocity);
    }
  }
  return PrescribedMotion();
}

BodyDescription description_or_throw(const SceneConfig& s, const BodyConfig& b) {
  const Shape shape = shape_from(b.shape, s.dimension);
  BodyDescription d = b.mass_given ? make_body_with_mass(b.name, shape, b.mass)
                                   : make_body(b.name, shape, b.density);
  if (b.center_of_mass_given) {
    d.center_of_mass = b.center_of_mass;
    d.inertia = uniform_inertia_about(shape, d.mass, b.center_of_mass);
  }
  if (b.inertia) d.inertia = *b.inertia;
  d.position = b.position;
  d.orientation = b.orientation;
  d.motion = b.motion;
  if (d.motion == MotionKind::Prescribed) d.prescribed = motion_from(b);
  d.initial_linear_velocity = b.velocity;
  d.initial_angular_velocity = b.angular_velocity;
  const auto& f = b.dofs;
  if (s.dimension == 2) {
    d.linear_factor = Vec3(f.x, 0, f.z);
    d.angular_factor = Vec3(0, f.ry, 0);
  } else {
    d.linear_factor = Vec3(f.x, f.y, f.z);
    d.angular_factor = Vec3(f.rx, f.ry, f.rz);
  }
  d.contact.restitution = b.contact.restitution;
  d.contact.friction = b.contact.friction;
  return d;
}

}  // namespace

BodyDescription body_description_from(const SceneConfig& s, const BodyConfig& b) {
  try {
    return description_or_throw(s, b);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(s.source_file, b.line, "bodies." + b.name, e.what());
  }
}

ShellPlacement shell_placement_from(const SceneConfig& s, const BodyConfig& b, Real dp, Real h) {
  ShellPlacement p;
  p.layout = b.shell.placement;
  p.dp = dp;
  p.layers = b.shell.layers > 0 ? b.shell.layers : layers_for_support(h, dp);
  p.lattice_origin = s.domain.tank.min;
  p.dimension = s.dimension;
  return p;
}

}  // namespace floatsph
