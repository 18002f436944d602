// The probes section: the keys of each entry from the entry table
// (configs/entry_options.h); the name, an elevation probe's line and a
// front probe's axis and direction here.
#include "configs/entry_options.h"
#include "configs/read_options.h"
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

ProbeConfig read_probe(const Field& field, const SceneConfig& scene, std::size_t index) {
  const auto& table = probe_options();
  const int dimension = scene.dimension;
  MapReader m(field, entry_keys(table));
  ProbeConfig p;
  // The type first: the name's default and the keys that apply depend on it.
  p.type = m.required("type").choice<ProbeKind>();
  read_entry_options(m, table, scene, p, [&](std::string_view name) {
    if (name == "name") {
      p.name = m.text("name", std::string(enum_name(p.type)) + "_" + std::to_string(index));
      if (auto f = m.find("name"))
        f->require(!p.name.empty() && p.name != "t", "must be a non-empty name other than 't'");
    } else if (name == "x" && dimension == 2) {
      p.at.x() = m.required("x").real();
    } else if (name == "x") {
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
    } else if (name == "axis") {
      p.axis = m.has("axis") ? read_axis(m.at("axis"), dimension) : 0;
    } else if (name == "direction") {
      p.direction = m.has("direction") ? read_direction(m.at("direction")) : 1;
    }
  });
  return p;
}

}  // namespace

std::vector<ProbeConfig> read_probes(const Field& field, const SceneConfig& scene) {
  std::vector<ProbeConfig> probes;
  const auto items = field.items();
  for (std::size_t i = 0; i < items.size(); ++i) probes.push_back(read_probe(items[i], scene, i));
  return probes;
}

}  // namespace floatsph
