// The moorings and joints sections (which body is which is checked later,
// in scene_validator.cpp).

#include "configs/scene_sections.h"

namespace floatsph {
namespace {

Real non_negative(const MapReader& m, std::string_view key, Real fallback) {
  auto f = m.find(key);
  if (!f) return fallback;
  const Real v = f->real();
  f->require(v >= 0, "must be >= 0");
  return v;
}

std::string name_of(const MapReader& m, const std::string& fallback) {
  const std::string name = m.text("name", fallback);
  if (auto f = m.find("name")) f->require(!name.empty(), "must be a non-empty name");
  return name;
}

MooringConfig read_mooring(const Field& field, int dimension, std::size_t index) {
  MapReader m(field, {"name", "body", "anchor", "fairlead", "law", "k1", "k2", "d1", "rest_length",
                      "damping", "two_sided"});
  MooringConfig c;
  c.name = name_of(m, "line_" + std::to_string(index));
  c.body = m.required("body").text();
  c.anchor = m.required("anchor").point(dimension);
  c.fairlead = m.required("fairlead").point(dimension);
  c.law = m.choice("law", MooringLaw::Bilinear);
  const Field k1 = m.required("k1");
  c.k1 = k1.real();
  k1.require(c.k1 >= 0, "must be >= 0");
  if (c.law == MooringLaw::Linear) {
    m.only(
        {"name", "body", "anchor", "fairlead", "law", "k1", "rest_length", "damping", "two_sided"},
        "a linear mooring");
  } else {
    const Field k2 = m.required("k2");
    c.k2 = k2.real();
    k2.require(c.k2 >= 0, "must be >= 0");
    const Field d1 = m.required("d1");
    c.d1 = d1.real();
    d1.require(c.d1 > 0, "must be > 0");
  }
  c.rest_length = non_negative(m, "rest_length", 0);
  c.damping = non_negative(m, "damping", 0);
  c.two_sided = m.boolean("two_sided", false);
  return c;
}

JointConfig read_joint(const Field& field, int dimension, std::size_t index) {
  MapReader m(field, {"name", "type", "body", "other", "pivot", "axis", "stiffness", "damping",
                      "rest_angle_deg"});
  JointConfig j;
  j.name = name_of(m, "joint_" + std::to_string(index));
  j.type = m.choice("type", JointType::Hinge);
  j.body = m.required("body").text();
  j.other = m.text("other", "ground");
  j.pivot = m.required("pivot").point(dimension);
  if (dimension == 2) {
    m.forbid("axis", "a 2D hinge always turns about y; leave axis out");
    j.axis = Vec3(0, -1, 0);
  } else if (auto f = m.find("axis")) {
    j.axis = f->point(3);
    f->require(j.axis.norm() > 1e-12, "must not be zero");
    j.axis.normalize();
  }
  j.stiffness = non_negative(m, "stiffness", 0);
  j.damping = non_negative(m, "damping", 0);
  j.rest_angle_deg = m.real("rest_angle_deg", 0);
  return j;
}

}  // namespace

std::vector<MooringConfig> read_moorings(const Field& field, int dimension) {
  std::vector<MooringConfig> out;
  const auto items = field.items();
  for (std::size_t i = 0; i < items.size(); ++i)
    out.push_back(read_mooring(items[i], dimension, i));
  return out;
}

std::vector<JointConfig> read_joints(const Field& field, int dimension) {
  std::vector<JointConfig> out;
  const auto items = field.items();
  for (std::size_t i = 0; i < items.size(); ++i) out.push_back(read_joint(items[i], dimension, i));
  return out;
}

}  // namespace floatsph
