// Bodies, moorings and joints as JSON trees.
#include "configs/tree_helpers.h"

namespace floatsph::tree {
namespace {

SceneJson shape_tree(const ShapeConfig& s, const Ctx& c) {
  SceneJson out = SceneJson::object();
  out["type"] = choice(s.type);
  switch (s.type) {
    case ShapeType::Box:
      out["size"] = vec(s.size, c);
      break;
    case ShapeType::Circle:
    case ShapeType::Sphere:
      out["radius"] = num(s.radius);
      break;
    case ShapeType::Cylinder:
      out["radius"] = num(s.radius);
      out["length"] = num(s.length);
      break;
    case ShapeType::Wedge:
      out["breadth"] = num(s.breadth);
      out["deadrise_deg"] = num(s.deadrise_deg);
      break;
    case ShapeType::Polygon:
      out["points"] = points(s.points, c);
      break;
  }
  return out;
}

SceneJson quaternion_tree(const Quat& q) {
  SceneJson out = SceneJson::object();
  out["quaternion"] = SceneJson::array({num(q.w()), num(q.x()), num(q.y()), num(q.z())});
  return out;
}

SceneJson inertia_tree(const Mat3& m, const Ctx& c) {
  if (c.dim == 2) return num(m(1, 1));
  SceneJson rows = SceneJson::array();
  for (int i = 0; i < 3; ++i) rows.push_back(vec3(m.row(i).transpose()));
  return rows;
}

SceneJson prescribed_tree(const PrescribedMotionConfig& p, const Ctx& c) {
  SceneJson out = SceneJson::object();
  out["type"] = choice(p.type);
  switch (p.type) {
    case PrescribedKind::ConstantVelocity:
      break;
    case PrescribedKind::Sinusoid:
      out["amplitude"] = vec(p.amplitude, c);
      out["period"] = num(p.period);
      out["phase"] = num(p.phase);
      out["ramp"] = num(p.ramp);
      break;
    case PrescribedKind::VelocityTable: {
      SceneJson rows = SceneJson::array();
      for (const auto& r : p.table) {
        SceneJson row = SceneJson::array({num(r.t)});
        for (const auto& v : vec(r.velocity, c)) row.push_back(v);
        rows.push_back(std::move(row));
      }
      out["table"] = std::move(rows);
      break;
    }
  }
  return out;
}

SceneJson dofs_tree(const DofMask& d, const Ctx& c) {
  SceneJson out = SceneJson::array();
  const bool flags[] = {d.x, d.y, d.z, d.rx, d.ry, d.rz};
  const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  for (int i = 0; i < 6; ++i) {
    const bool in_plane = i == 0 || i == 2 || i == 4;
    if (flags[i] && (c.dim == 3 || in_plane)) out.push_back(names[i]);
  }
  return out;
}

SceneJson body_tree(const BodyConfig& b, const SceneConfig& s, const Ctx& c) {
  const auto write = [&](std::string_view name, SceneJson& out) {
    if (name == "name") {
      out["name"] = b.name;
    } else if (name == "shape") {
      out["shape"] = shape_tree(b.shape, c);
    } else if (name == "angle_deg") {
      if (c.dim == 2) {
        out["angle_deg"] = num(b.angle_deg);
        if (c.resolved) out["orientation"] = quaternion_tree(b.orientation);
      }
    } else if (name == "orientation") {
      if (c.dim == 3) out["orientation"] = quaternion_tree(b.orientation);
    } else if (name == "density") {
      if (c.resolved || !b.mass_given) out["density"] = num(b.density);
    } else if (name == "mass") {
      if (c.resolved || b.mass_given) out["mass"] = num(b.mass);
      if (c.resolved) out["mass_given"] = b.mass_given;
    } else if (name == "center_of_mass") {
      if (c.resolved || b.center_of_mass_given) out["center_of_mass"] = vec(b.center_of_mass, c);
      if (c.resolved) out["center_of_mass_given"] = b.center_of_mass_given;
    } else if (name == "inertia") {
      if (b.inertia) out["inertia"] = inertia_tree(*b.inertia, c);
    } else if (name == "velocity") {
      const bool no_velocity_key = b.motion == MotionKind::Prescribed &&
                                   b.prescribed.type != PrescribedKind::ConstantVelocity;
      if (c.resolved || !no_velocity_key) out["velocity"] = vec(b.velocity, c);
    } else if (name == "angular_velocity") {
      out["angular_velocity"] = angular(b.angular_velocity, c);
    } else if (name == "prescribed") {
      out["prescribed"] = prescribed_tree(b.prescribed, c);
    } else if (name == "dofs") {
      out["dofs"] = dofs_tree(b.dofs, c);
    } else if (name == "contact") {
      out["contact"] = entry_tree(contact_options(), b.contact, s, c, {});
    } else if (name == "shell") {
      out["shell"] = entry_tree(shell_options(), b.shell, s, c, {});
    }
  };
  return entry_tree(body_options(), b, s, c, write);
}

}  // namespace

SceneJson bodies_tree(const SceneConfig& s, const Ctx& c) {
  SceneJson out = SceneJson::array();
  for (const auto& b : s.bodies) out.push_back(body_tree(b, s, c));
  return out;
}

SceneJson moorings_tree(const SceneConfig& s, const Ctx& c) {
  SceneJson out = SceneJson::array();
  for (const auto& m : s.moorings) {
    out.push_back(
        entry_tree(mooring_options(), m, s, c, [&](std::string_view name, SceneJson& line) {
          if (name == "name") {
            line["name"] = m.name;
          } else if (name == "seabed" && m.seabed_given) {
            line["seabed"] = entry_tree(seabed_options(), m.seabed, s, c, {});
          }
        }));
  }
  return out;
}

SceneJson joints_tree(const SceneConfig& s, const Ctx& c) {
  SceneJson out = SceneJson::array();
  for (const auto& j : s.joints) {
    out.push_back(
        entry_tree(joint_options(), j, s, c, [&](std::string_view name, SceneJson& joint) {
          if (name == "name") {
            joint["name"] = j.name;
          } else if (name == "axis" && c.dim == 3) {
            joint["axis"] = vec3(j.axis);
          }
        }));
  }
  return out;
}

}  // namespace floatsph::tree
