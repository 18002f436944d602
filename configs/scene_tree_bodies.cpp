// Bodies, moorings and joints as OutValue trees.
#include "configs/tree_helpers.h"

namespace floatsph::tree {
namespace {

OutValue shape_tree(const ShapeConfig& s, const Ctx& c) {
  OutValue out = OutValue::map().add("type", choice(s.type));
  switch (s.type) {
    case ShapeType::Box:
      out.add("size", vec(s.size, c));
      break;
    case ShapeType::Circle:
    case ShapeType::Sphere:
      out.add("radius", num(s.radius));
      break;
    case ShapeType::Cylinder:
      out.add("radius", num(s.radius)).add("length", num(s.length));
      break;
    case ShapeType::Wedge:
      out.add("breadth", num(s.breadth)).add("deadrise_deg", num(s.deadrise_deg));
      break;
    case ShapeType::Polygon:
      out.add("points", points(s.points, c));
      break;
  }
  return out;
}

OutValue quaternion_tree(const Quat& q) {
  OutValue wxyz =
      OutValue::list().push(num(q.w())).push(num(q.x())).push(num(q.y())).push(num(q.z()));
  return OutValue::map().add("quaternion", std::move(wxyz));
}

OutValue inertia_tree(const Mat3& m, const Ctx& c) {
  if (c.dim == 2) return num(m(1, 1));
  OutValue rows = OutValue::list();
  for (int i = 0; i < 3; ++i) rows.push(vec3(m.row(i).transpose()));
  return rows;
}

OutValue prescribed_tree(const PrescribedMotionConfig& p, const Ctx& c) {
  OutValue out = OutValue::map().add("type", choice(p.type));
  if (p.type == PrescribedType::Sinusoid) {
    out.add("amplitude", vec(p.amplitude, c))
        .add("period", num(p.period))
        .add("phase", num(p.phase));
  } else if (p.type == PrescribedType::Table) {
    OutValue rows = OutValue::list();
    for (const auto& r : p.table) {
      OutValue row = OutValue::list().push(num(r.t));
      const OutValue velocity = vec(r.velocity, c);
      for (const auto& v : velocity.items()) row.push(v);
      rows.push(std::move(row));
    }
    out.add("table", std::move(rows));
  }
  return out;
}

OutValue dofs_tree(const DofMask& d, const Ctx& c) {
  OutValue out = OutValue::list();
  const bool flags[] = {d.x, d.y, d.z, d.rx, d.ry, d.rz};
  const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  for (int i = 0; i < 6; ++i) {
    const bool in_plane = i == 0 || i == 2 || i == 4;
    if (flags[i] && (c.dim == 3 || in_plane)) out.push(txt(names[i]));
  }
  return out;
}

OutValue body_tree(const BodyConfig& b, const Ctx& c) {
  OutValue out = OutValue::map();
  out.add("name", txt(b.name))
      .add("shape", shape_tree(b.shape, c))
      .add("position", vec(b.position, c));
  if (c.dim == 2) {
    out.add("angle_deg", num(b.angle_deg));
    if (c.resolved) out.add("orientation", quaternion_tree(b.orientation));
  } else {
    out.add("orientation", quaternion_tree(b.orientation));
  }
  if (c.resolved || !b.mass_given) out.add("density", num(b.density));
  if (c.resolved || b.mass_given) out.add("mass", num(b.mass));
  if (c.resolved) out.add("mass_given", flag(b.mass_given));
  if (c.resolved || b.center_of_mass_given) out.add("center_of_mass", vec(b.center_of_mass, c));
  if (c.resolved) out.add("center_of_mass_given", flag(b.center_of_mass_given));
  if (b.inertia) out.add("inertia", inertia_tree(*b.inertia, c));
  out.add("motion", choice(b.motion));
  const bool no_velocity_key =
      b.motion == MotionChoice::Prescribed && b.prescribed.type != PrescribedType::Constant;
  if (c.resolved || !no_velocity_key) out.add("velocity", vec(b.velocity, c));
  out.add("angular_velocity", angular(b.angular_velocity, c));
  out.add("prescribed", prescribed_tree(b.prescribed, c));
  out.add("dofs", dofs_tree(b.dofs, c));
  out.add("contact", OutValue::map()
                         .add("restitution", num(b.contact.restitution))
                         .add("friction", num(b.contact.friction)));
  out.add("shell", OutValue::map()
                       .add("placement", choice(b.shell.placement))
                       .add("layers", count(b.shell.layers)));
  return out;
}

}  // namespace

OutValue bodies_tree(const SceneConfig& s, const Ctx& c) {
  OutValue out = OutValue::list();
  for (const auto& b : s.bodies) out.push(body_tree(b, c));
  return out;
}

OutValue moorings_tree(const SceneConfig& s, const Ctx& c) {
  OutValue out = OutValue::list();
  for (const auto& m : s.moorings) {
    OutValue line = OutValue::map();
    line.add("name", txt(m.name)).add("body", txt(m.body));
    line.add("anchor", vec(m.anchor, c)).add("fairlead", vec(m.fairlead, c));
    line.add("law", choice(m.law)).add("k1", num(m.k1));
    if (m.law != MooringLawChoice::Linear) line.add("k2", num(m.k2)).add("d1", num(m.d1));
    line.add("rest_length", num(m.rest_length)).add("damping", num(m.damping));
    line.add("two_sided", flag(m.two_sided));
    out.push(std::move(line));
  }
  return out;
}

OutValue joints_tree(const SceneConfig& s, const Ctx& c) {
  OutValue out = OutValue::list();
  for (const auto& j : s.joints) {
    OutValue joint = OutValue::map();
    joint.add("name", txt(j.name)).add("type", choice(j.type));
    joint.add("body", txt(j.body)).add("other", txt(j.other)).add("pivot", vec(j.pivot, c));
    if (c.dim == 3) joint.add("axis", vec3(j.axis));
    joint.add("stiffness", num(j.stiffness)).add("damping", num(j.damping));
    joint.add("rest_angle_deg", num(j.rest_angle_deg));
    out.push(std::move(joint));
  }
  return out;
}

}  // namespace floatsph::tree
