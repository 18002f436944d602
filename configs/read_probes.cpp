// The probes and output sections.
#include "configs/scene_sections.h"

namespace floatsph {
namespace {

int read_axis(const Field& f, int dimension) {
  const std::string a = f.text();
  if (a == "x") return 0;
  if (a == "y" && dimension == 3) return 1;
  if (a == "z") return 2;
  fail_choice(f, a,
              dimension == 2 ? std::vector<std::string>{"x", "z"}
                             : std::vector<std::string>{"x", "y", "z"});
}

int read_direction(const Field& f) {
  const std::string d = f.text();
  if (d == "+" || d == "max" || d == "positive") return 1;
  if (d == "-" || d == "min" || d == "negative") return -1;
  fail_choice(f, d, {"+", "-", "max", "min"});
}

ProbeConfig read_probe(const Field& field, int dimension, std::size_t index) {
  MapReader m(field, {"name", "type", "at", "x", "y", "axis", "direction"});
  ProbeConfig p;
  p.type = m.required("type").choice<ProbeKind>();
  const std::string type(enum_name(p.type));
  p.name = m.text("name", type + "_" + std::to_string(index));
  if (auto f = m.find("name"))
    f->require(!p.name.empty() && p.name != "t", "must be a non-empty name other than 't'");

  switch (p.type) {
    case ProbeKind::Pressure:
      m.only({"name", "type", "at"}, "a pressure probe");
      p.at = m.required("at").point(dimension);
      break;
    case ProbeKind::Elevation:
      if (dimension == 2) {
        m.only({"name", "type", "x"}, "a 2D elevation probe");
        p.at.x() = m.required("x").real();
      } else {
        m.only({"name", "type", "x", "y"}, "a 3D elevation probe");
        const Field x = m.required("x");
        if (x.is_sequence()) {  // x: [x, y]
          m.forbid("y", "is already given in x: [x, y]");
          const std::vector<Real> xy = x.numbers();
          x.require(xy.size() == 2, "expected a number or [x, y]");
          p.at.x() = xy[0];
          p.at.y() = xy[1];
        } else {
          p.at.x() = x.real();
          p.at.y() = m.required("y").real();
        }
      }
      break;
    case ProbeKind::Front:
      m.only({"name", "type", "axis", "direction"}, "a front probe");
      p.axis = m.has("axis") ? read_axis(m.at("axis"), dimension) : 0;
      p.direction = m.has("direction") ? read_direction(m.at("direction")) : 1;
      break;
    case ProbeKind::KineticEnergy:
    case ProbeKind::Mass:
      m.only({"name", "type"}, "a " + type + " probe");
      break;
  }
  return p;
}

}  // namespace

std::vector<ProbeConfig> read_probes(const Field& field, int dimension) {
  std::vector<ProbeConfig> probes;
  const auto items = field.items();
  for (std::size_t i = 0; i < items.size(); ++i)
    probes.push_back(read_probe(items[i], dimension, i));
  return probes;
}

}  // namespace floatsph
