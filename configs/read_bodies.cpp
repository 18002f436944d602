// The bodies section: one entry per rigid body.
#include "configs/body_sections.h"
#include "configs/config_error.h"
#include "configs/scene_sections.h"
#include "configs/scheme_presets.h"
#include "configs/shape_geometry.h"

namespace floatsph {
namespace {

void read_mass(const MapReader& m, BodyConfig& b, int dimension) {
  m.exclusive("density", "mass");
  const Real measure = shape_measure(b.shape, dimension);
  if (auto f = m.find("mass")) {
    b.mass = f->real();
    f->require(b.mass > 0, "must be > 0");
    b.mass_given = true;
    b.density = b.mass / measure;
  } else if (auto g = m.find("density")) {
    b.density = g->real();
    g->require(b.density > 0, "must be > 0");
    b.mass_given = false;
    b.mass = b.density * measure;
  } else {
    throw ConfigError(m.self().source().file(), m.self().line(), m.self().path() + ".density",
                      "missing required key 'density' or 'mass' in " + m.self().path(), false,
                      m.self().from_override());
  }
}

void read_contact(const Field& field, ContactConfig& c) {
  MapReader m(field, {"restitution", "friction"});
  if (auto f = m.find("restitution")) {
    c.restitution = f->real();
    f->require(c.restitution >= 0 && c.restitution <= 1, "must be between 0 and 1");
  }
  if (auto f = m.find("friction")) {
    c.friction = f->real();
    f->require(c.friction >= 0, "must be >= 0");
  }
}

void read_shell(const Field& field, ShellConfig& s) {
  MapReader m(field, {"placement", "layers"});
  s.placement = m.choice("placement", s.placement);
  if (auto f = m.find("layers")) {
    s.layers = f->integer();
    f->require(s.layers >= 0 && s.layers <= 20, "must be between 0 (auto) and 20");
  }
}

void read_motion(const MapReader& m, BodyConfig& b, int dimension) {
  b.motion = m.choice("motion", MotionKind::Free);
  if (auto f = m.find("velocity")) b.velocity = f->point(dimension);
  if (auto f = m.find("angular_velocity"))
    b.angular_velocity = read_angular_velocity(*f, dimension);
  if (auto f = m.find("prescribed")) b.prescribed = read_prescribed(*f, dimension);

  const bool moving = b.velocity.norm() > 0 || b.angular_velocity.norm() > 0;
  if (b.motion == MotionKind::Fixed && moving) {
    (m.has("velocity") ? m.at("velocity") : m.at("angular_velocity"))
        .fail("a fixed body does not move; use motion: prescribed");
  }
  if (b.motion == MotionKind::Prescribed && b.prescribed.type == PrescribedKind::VelocityTable) {
    m.forbid("velocity", "comes from the prescribed table; leave it out");
  }
  if (b.motion == MotionKind::Prescribed && b.prescribed.type == PrescribedKind::Sinusoid) {
    m.forbid("velocity", "comes from the sinusoid's amplitude and period; leave it out");
  }
  b.dofs = m.has("dofs") ? read_dofs(m.at("dofs"), dimension) : default_dofs(dimension);
}

BodyConfig read_body(const Field& field, int dimension, Preset preset, std::size_t index) {
  MapReader m(field, {"name", "shape", "position", "angle_deg", "orientation", "density", "mass",
                      "center_of_mass", "inertia", "motion", "velocity", "angular_velocity",
                      "prescribed", "dofs", "contact", "shell"});
  BodyConfig b;
  b.name = m.text("name", "body_" + std::to_string(index));
  if (auto f = m.find("name")) {
    f->require(!b.name.empty() && b.name != "ground",
               "must be a non-empty name other than 'ground'");
  }
  b.shape = read_shape(m.required("shape"), dimension);
  b.position = m.required("position").point(dimension);

  if (dimension == 2) {
    m.forbid("orientation", "is for 3D bodies; use angle_deg in 2D");
    b.angle_deg = m.real("angle_deg", 0);
    b.orientation = orientation_from_angle_deg(b.angle_deg);
  } else {
    m.forbid("angle_deg", "is for 2D bodies; use orientation in 3D");
    if (auto f = m.find("orientation")) b.orientation = read_orientation(*f);
  }

  read_mass(m, b, dimension);
  if (auto f = m.find("center_of_mass")) {
    b.center_of_mass = f->point(dimension);
    b.center_of_mass_given = true;
  } else {
    b.center_of_mass = shape_centroid(b.shape);
  }
  if (auto f = m.find("inertia")) b.inertia = read_inertia(*f, dimension);

  read_motion(m, b, dimension);
  if (auto f = m.find("contact")) read_contact(*f, b.contact);
  b.shell.placement = shell_placement_preset(preset);
  if (auto f = m.find("shell")) read_shell(*f, b.shell);
  return b;
}

}  // namespace

std::vector<BodyConfig> read_bodies(const Field& field, int dimension, Preset preset) {
  std::vector<BodyConfig> bodies;
  const auto items = field.items();
  for (std::size_t i = 0; i < items.size(); ++i) {
    bodies.push_back(read_body(items[i], dimension, preset, i));
  }
  return bodies;
}

}  // namespace floatsph
