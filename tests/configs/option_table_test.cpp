// Every number and switch of the option table (configs/scene_options.h) is
// read from its key and written back under the same key in the resolved
// scene: one `--set key=value` per row, a value other than the default, and
// nothing else changes but the values derived from it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <variant>

#include "configs/entry_options.h"
#include "configs/scene_loader.h"
#include "configs/scene_options.h"
#include "configs/scene_writer.h"
#include "scene_test_support.h"

namespace floatsph {
namespace {

using test::kMinimal2d;

// "/scheme/viscosity/alpha" for "scheme.viscosity.alpha".
nlohmann::ordered_json::json_pointer pointer(std::string_view key) {
  std::string p(1, '/');
  for (const char ch : key) p.push_back(ch == '.' ? '/' : ch);
  return nlohmann::ordered_json::json_pointer(p);
}

// The leaves of `a` that differ in `b`, as "/scheme/cfl".
std::set<std::string> changed_leaves(const SceneJson& a, const SceneJson& b) {
  std::set<std::string> out;
  const SceneJson fa = a.flatten(), fb = b.flatten();
  for (const auto& [path, value] : fb.items()) {
    if (path.rfind("/overrides", 0) == 0) continue;  // the --set list itself
    if (!fa.contains(path) || fa.at(path) != value) out.insert(path);
  }
  return out;
}

// Values derived from a key, which change with it; a key of a switch map
// (`xsph.epsilon`) also turns the switch on.
std::set<std::string> derived_from(std::string_view key) {
  const std::set<std::string> h = {"/scheme/h_over_dp", "/scheme/coefh", "/scheme/smoothing_length",
                                   "/domain/tank/layers"};
  if (key == "time.end") return {"/time/output_interval", "/time/probe_interval"};
  if (key == "time.output_interval") return {"/time/probe_interval"};
  if (key == "fluid.dp") return {"/scheme/smoothing_length"};
  if (key == "scheme.h_over_dp" || key == "scheme.coefh") return h;
  const std::string k(key);
  const std::string parent = k.substr(0, k.rfind('.'));
  const SceneOption* group = find_option(parent);
  if (group && group->form == ShortForm::Switch) return {pointer(parent + ".enabled").to_string()};
  return {};
}

TEST(OptionTable, EveryNumberAndSwitchIsReadAndWrittenUnderItsKey) {
  int checked = 0;
  for (const auto& row : scene_options()) {
    if (row.kind != OptionKind::Value && row.kind != OptionKind::Required &&
        row.kind != OptionKind::Alias)
      continue;
    // The `waves` section's keys on a scene that has one.
    const std::string base =
        std::string_view(row.key).rfind("waves.", 0) == 0 ? test::kWaves2d : kMinimal2d;
    const SceneConfig defaults = load_scene_from_string(base);
    const SceneJson before = scene_json(defaults);
    SceneConfig probe = defaults;
    const OptionRef member = row.at(probe);
    // The enum tests cover choices; points and name lists: the test below;
    // names (waves.paddle): the waves tests.
    if (std::holds_alternative<ChoiceRef>(member) || std::holds_alternative<Vec3*>(member) ||
        std::holds_alternative<std::vector<std::string>*>(member) ||
        std::holds_alternative<std::string*>(member))
      continue;
    const SceneJson old_value = before.at(pointer(row.key));
    bool done = false;
    // 1e-6: time.dt_min must stay below the estimated first step (about 1e-4 s).
    for (const double candidate : {0.5, 0.25, 0.75, 3.0, 1.0, 2.0, 1e-6}) {
      std::string text;
      if (std::holds_alternative<bool*>(member)) {
        text = old_value.get<bool>() ? "false" : "true";
      } else if (std::holds_alternative<Real*>(member)) {
        if (candidate == old_value.get<double>()) continue;
        text = std::to_string(candidate);
      } else {
        if (std::round(candidate) != candidate || candidate == old_value.get<double>()) continue;
        text = std::to_string(static_cast<int>(candidate));
      }
      SceneConfig s;
      try {
        s = load_scene_from_string(base, {std::string(row.key) + "=" + text});
      } catch (const ConfigError&) {
        continue;  // outside this row's range: the next candidate
      }
      const SceneJson whole = scene_json(s);
      // Its own member and nothing else (no two rows on one member).
      std::set<std::string> changed = changed_leaves(before, whole);
      changed.erase(pointer(row.key).to_string());
      for (const auto& d : derived_from(row.key)) changed.erase(d);
      EXPECT_EQ(changed, std::set<std::string>{}) << row.key << "=" << text;
      const SceneJson after = whole.at(pointer(row.key));
      if (after.is_boolean()) {
        EXPECT_EQ(after.get<bool>(), text == "true") << row.key;
      } else {
        EXPECT_NEAR(after.get<double>(), std::stod(text), 1e-12) << row.key;
      }
      done = true;
      ++checked;
      break;
    }
    EXPECT_TRUE(done) << row.key << ": no value other than the default was accepted";
  }
  // time 6, fluid density/dp/gamma 3, domain tank.open_top/tank.layers/
  // bounds_margin 3, output.particles 1, scheme 19 (h_over_dp, coefh, 5 of
  // viscosity, delta, neighbor_skin, cfl, xsph 2, shepard_every,
  // tensile_correction 2, body_tension, shifting 3), coupling 5 (interval_steps,
  // body_substeps, added_mass.coefficient, added_mass.memory, exclude_fluid),
  // collisions 1, waves 6 (depth, height, period, ramp, second_order,
  // probe_distance).
  EXPECT_EQ(checked, 6 + 3 + 3 + 1 + 19 + 5 + 1 + 6);
}

// "[0.5, -1.25]": the list of a 2D point's written components.
std::string flow_list(const SceneJson& list) {
  std::string text = "[";
  for (const auto& item : list) {
    if (text.size() > 1) text += ", ";
    text += item.is_string() ? item.get<std::string>() : std::to_string(item.get<double>());
  }
  return text + "]";
}

// Every point (a list of `dimension` numbers) and list of names of the table
// is read from its key and written back as such under it.
TEST(OptionTable, EveryPointAndNameListIsReadAndWrittenUnderItsKey) {
  const SceneConfig defaults = load_scene_from_string(kMinimal2d);
  const SceneJson before = scene_json(defaults);
  std::vector<std::string> checked;
  for (const auto& row : scene_options()) {
    if (row.kind != OptionKind::Value && row.kind != OptionKind::Required) continue;
    SceneConfig probe = defaults;
    const OptionRef member = row.at(probe);
    const bool point = std::holds_alternative<Vec3*>(member);
    if (!point && !std::holds_alternative<std::vector<std::string>*>(member)) continue;
    const SceneJson old_value = before.at(pointer(row.key));
    SceneJson expected;
    SceneConfig s;
    bool loaded = false;
    // A point moved by -0.5 or +0.5 in each component (one keeps the fluid
    // inside the tank); a list of names: its first name dropped, reversed.
    for (const double shift : {-0.5, 0.5}) {
      expected = SceneJson::array();
      if (point) {
        ASSERT_EQ(old_value.size(), 2u) << row.key;  // [x, z] in 2D
        for (const auto& c : old_value) expected.push_back(c.get<double>() + shift);
      } else {
        ASSERT_GE(old_value.size(), 2u) << row.key;
        for (std::size_t i = old_value.size() - 1; i >= 1; --i) expected.push_back(old_value[i]);
      }
      try {
        s = load_scene_from_string(kMinimal2d, {std::string(row.key) + "=" + flow_list(expected)});
      } catch (const ConfigError&) {
        continue;
      }
      loaded = true;
      break;
    }
    ASSERT_TRUE(loaded) << row.key << ": no other value was accepted";
    const SceneJson whole = scene_json(s);
    EXPECT_EQ(whole.at(pointer(row.key)), expected) << row.key;
    std::set<std::string> changed = changed_leaves(before, whole);
    for (auto it = changed.begin(); it != changed.end();) {
      it = it->rfind(pointer(row.key).to_string(), 0) == 0 ? changed.erase(it) : std::next(it);
    }
    // The tank's size sets the escape margin; its floor, the fluid depth of
    // the automatic sound speed.
    if (point) {
      changed.erase("/domain/bounds_margin");
      changed.erase("/fluid/sound_speed");
    }
    EXPECT_EQ(changed, std::set<std::string>{}) << row.key;
    checked.push_back(std::string(row.key));
  }
  EXPECT_EQ(checked,
            (std::vector<std::string>{"domain.tank.min", "domain.tank.max", "output.fields"}));
  // A point of the wrong length and a name given twice are refused.
  EXPECT_THROW(load_scene_from_string(kMinimal2d, {"domain.tank.max=[4, 0, 3]"}), ConfigError);
  EXPECT_THROW(load_scene_from_string(kMinimal2d, {"output.fields=[mass, id, mass]"}), ConfigError);
}

// kMinimal2d with a body held by one bilinear mooring and one hinge.
const std::string kLinked2d = std::string(kMinimal2d) + R"(bodies:
  - {name: box, shape: {type: box, size: [0.2, 0.1]}, position: [2, 1.2], density: 500}
moorings:
  - {body: box, anchor: [1.5, 0], fairlead: [-0.1, -0.05], k1: 100, k2: 1000, d1: 0.01}
joints:
  - {body: box, pivot: [2, 1.2]}
damping_zones:
  - {start: 3, end: 4}
)";

// kMinimal2d with a body held by a lumped line on a seabed.
const std::string kLumped2d = std::string(kMinimal2d) + R"(bodies:
  - {name: box, shape: {type: box, size: [0.2, 0.1]}, position: [2, 1.2], density: 500}
moorings:
  - {body: box, anchor: [1.5, 0], fairlead: [-0.1, -0.05], law: lumped, length: 1.3,
     diameter: 0.01, mass_per_length: 1, ea: 500, seabed: {level: 0}}
)";

// Every number and switch of an entry table, set on the first entry by
// `--set SECTION[0].KEY=VALUE` (a value other than the one in `scene`), is
// written back under /SECTION/0/KEY and changes nothing else. Rows the
// first entry does not take (a lumped line's keys on a bilinear one) are
// left out. Returns the keys checked.
template <class Entry>
std::vector<std::string> round_trip_entry_rows(const EntryTable<Entry>& table,
                                               const std::string& scene = kLinked2d) {
  const SceneJson before = scene_json(load_scene_from_string(scene));
  std::vector<std::string> checked;
  for (const auto& row : table.rows) {
    if (row.kind != OptionKind::Value && row.kind != OptionKind::Required) continue;
    Entry probe;
    const OptionRef member = row.at(probe);
    const bool is_bool = std::holds_alternative<bool*>(member);
    const bool is_int = std::holds_alternative<int*>(member);
    if (!is_bool && !is_int && !std::holds_alternative<Real*>(member)) continue;
    // "contact.friction" below "bodies[]."; its path /bodies/0/contact/friction.
    const std::string name(entry_option_below(row.key));
    std::string path = "/";  // appended in steps: GCC 12 warns (-Wrestrict) on "/" + ...
    path += table.section;
    path += "/0" + pointer(name).to_string();
    if (!before.contains(nlohmann::ordered_json::json_pointer(path))) continue;
    const SceneJson old_value = before.at(nlohmann::ordered_json::json_pointer(path));
    bool done = false;
    for (const double candidate : {0.5, 0.25, 3.0, 2.0}) {
      std::string text;
      if (is_bool) {
        text = old_value.get<bool>() ? "false" : "true";
      } else if (is_int) {
        if (candidate != std::floor(candidate) || candidate == old_value.get<double>()) continue;
        text = std::to_string(static_cast<int>(candidate));
      } else {
        if (candidate == old_value.get<double>()) continue;
        text = std::to_string(candidate);
      }
      const std::string set = std::string(table.section) + "[0]." + name + "=" + text;
      SceneConfig s;
      try {
        s = load_scene_from_string(scene, {set});
      } catch (const ConfigError&) {
        continue;  // outside this row's range: the next candidate
      }
      const SceneJson whole = scene_json(s);
      std::set<std::string> changed = changed_leaves(before, whole);
      changed.erase(path);
      EXPECT_EQ(changed, std::set<std::string>{}) << set;
      const SceneJson after = whole.at(nlohmann::ordered_json::json_pointer(path));
      if (is_bool) {
        EXPECT_EQ(after.get<bool>(), text == "true") << set;
      } else {
        EXPECT_NEAR(after.get<double>(), std::stod(text), 1e-12) << set;
      }
      done = true;
      checked.push_back(name);
      break;
    }
    EXPECT_TRUE(done) << row.key << ": no other value was accepted";
  }
  return checked;
}

TEST(OptionTable, EveryNumberAndSwitchOfAMooringOrJointIsReadAndWrittenUnderItsKey) {
  EXPECT_EQ(round_trip_entry_rows(mooring_options()),
            (std::vector<std::string>{"k1", "k2", "d1", "rest_length", "damping", "two_sided"}));
  EXPECT_EQ(round_trip_entry_rows(mooring_options(), kLumped2d),
            (std::vector<std::string>{"segments", "length", "diameter", "mass_per_length", "ea",
                                      "axial_damping", "damping_ratio", "cd_normal", "cd_axial",
                                      "ca_normal", "ca_axial"}));
  EXPECT_EQ(round_trip_entry_rows(seabed_options(), kLumped2d),
            (std::vector<std::string>{"seabed.level", "seabed.stiffness", "seabed.damping",
                                      "seabed.friction", "seabed.friction_velocity"}));
  EXPECT_EQ(round_trip_entry_rows(joint_options()),
            (std::vector<std::string>{"stiffness", "damping", "rest_angle_deg"}));
}

TEST(OptionTable, EveryNumberOfADampingZoneIsReadAndWrittenUnderItsKey) {
  EXPECT_EQ(round_trip_entry_rows(damping_zone_options()),
            (std::vector<std::string>{"start", "end", "strength"}));
}

TEST(OptionTable, EveryNumberAndSwitchOfABodyIsReadAndWrittenUnderItsKey) {
  // The body's own rows are points, choices and custom keys; its numbers
  // are those of its contact and shell maps.
  EXPECT_EQ(round_trip_entry_rows(body_options()), std::vector<std::string>{});
  EXPECT_EQ(round_trip_entry_rows(contact_options()),
            (std::vector<std::string>{"contact.restitution", "contact.friction"}));
  EXPECT_EQ(round_trip_entry_rows(shell_options()), std::vector<std::string>{"shell.layers"});
  const SceneJson box = scene_json(load_scene_from_string(kLinked2d)).at("bodies").at(0);
  EXPECT_EQ(box.at("contact").at("restitution"), 0.0);
  EXPECT_EQ(box.at("contact").at("friction"), 0.5);
  EXPECT_EQ(box.at("shell").at("layers"), 3);  // 0 = auto, resolved like the tank's
  // The body's point and choices, read from their rows and written back.
  const SceneJson set =
      scene_json(load_scene_from_string(kLinked2d,
                                        {"bodies[0].position=[2.5, 1.1]", "bodies[0].motion=fixed",
                                         "bodies[0].shell.placement=lattice"}))
          .at("bodies")
          .at(0);
  EXPECT_EQ(set.at("position"), SceneJson::array({2.5, 1.1}));
  EXPECT_EQ(box.at("motion"), "free");
  EXPECT_EQ(set.at("motion"), "fixed");
  EXPECT_EQ(box.at("shell").at("placement"), "surface");
  EXPECT_EQ(set.at("shell").at("placement"), "lattice");
  // A body's keys in the table's order (2D: the resolved orientation after
  // angle_deg, mass_given and center_of_mass_given after their values).
  std::vector<std::string> keys;
  for (const auto& [key, value] : box.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "name", "shape", "position", "angle_deg", "orientation", "density", "mass",
                      "mass_given", "center_of_mass", "center_of_mass_given", "motion", "velocity",
                      "angular_velocity", "prescribed", "dofs", "contact", "shell"}));
  // Out of range: restitution above 1, shell layers above 20.
  EXPECT_THROW(load_scene_from_string(kLinked2d, {"bodies[0].contact.restitution=1.5"}),
               ConfigError);
  EXPECT_THROW(load_scene_from_string(kLinked2d, {"bodies[0].shell.layers=21"}), ConfigError);
}

// A mooring's keys are written in the table's order; k2 and d1 only where
// the law has them, and a linear mooring given k2 is refused naming it.
TEST(OptionTable, AMooringIsWrittenInTableOrderWithTheKeysOfItsLaw) {
  const SceneJson bilinear = scene_json(load_scene_from_string(kLinked2d)).at("moorings").at(0);
  std::vector<std::string> keys;
  for (const auto& [key, value] : bilinear.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "body", "anchor", "fairlead", "law", "k1", "k2",
                                            "d1", "rest_length", "damping", "two_sided"}));
  EXPECT_EQ(bilinear.at("name"), "line_0");
  EXPECT_EQ(bilinear.at("law"), "bilinear");
  EXPECT_EQ(bilinear.at("d1"), 0.01);

  std::string linear_scene = kLinked2d;
  const std::string laws = "k1: 100, k2: 1000, d1: 0.01}";
  linear_scene.replace(linear_scene.find(laws), laws.size(), "law: linear, k1: 100}");
  const SceneJson linear = scene_json(load_scene_from_string(linear_scene)).at("moorings").at(0);
  EXPECT_FALSE(linear.contains("k2"));
  EXPECT_FALSE(linear.contains("d1"));
  EXPECT_EQ(linear.at("k1"), 100.0);
  try {
    load_scene_from_string(linear_scene, {"moorings[0].k2=5"});
    ADD_FAILURE() << "k2 on a linear mooring was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'k2' does not apply to a linear mooring (it takes: "
                                         "name, body, anchor, fairlead, law, k1, rest_length, "
                                         "damping, two_sided)"),
              std::string::npos)
        << e.what();
  }
}

// A lumped mooring is written with its own keys in the table's order (its
// seabed map only where it has one), none of a spring law's.
TEST(OptionTable, ALumpedMooringIsWrittenWithItsOwnKeys) {
  const SceneJson lumped = scene_json(load_scene_from_string(kLumped2d)).at("moorings").at(0);
  std::vector<std::string> keys;
  for (const auto& [key, value] : lumped.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "name", "body", "anchor", "fairlead", "law", "segments", "length", "diameter",
                      "mass_per_length", "ea", "axial_damping", "damping_ratio", "cd_normal",
                      "cd_axial", "ca_normal", "ca_axial", "start", "seabed"}));
  EXPECT_EQ(lumped.at("law"), "lumped");
  EXPECT_EQ(lumped.at("start"), "catenary");
  EXPECT_EQ(lumped.at("segments"), 20);
  keys.clear();
  for (const auto& [key, value] : lumped.at("seabed").items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"level", "stiffness", "damping", "friction",
                                            "friction_velocity"}));
  // Its choice round-trips; without a seabed map none is written.
  const SceneConfig straight = load_scene_from_string(kLumped2d, {"moorings[0].start=straight"});
  EXPECT_EQ(scene_json(straight).at("moorings").at(0).at("start"), "straight");
  std::string no_seabed = kLumped2d;
  const std::string seabed = ", seabed: {level: 0}";
  no_seabed.erase(no_seabed.find(seabed), seabed.size());
  EXPECT_FALSE(
      scene_json(load_scene_from_string(no_seabed)).at("moorings").at(0).contains("seabed"));
}

// A probe is written with the rows that apply to its type, in the table's
// order, and a pressure probe's point round-trips under probes[0].at.
TEST(OptionTable, AProbeIsWrittenWithTheKeysOfItsType) {
  const std::string scene = std::string(kMinimal2d) + R"(probes:
  - {type: pressure, at: [0.5, 0.25]}
  - {name: eta, type: elevation, x: 0.75}
  - {type: front, direction: min}
  - {type: mass}
)";
  const SceneJson probes = scene_json(load_scene_from_string(scene)).at("probes");
  auto keys = [&](std::size_t i) {
    std::vector<std::string> out;
    for (const auto& [key, value] : probes.at(i).items()) out.push_back(key);
    return out;
  };
  EXPECT_EQ(keys(0), (std::vector<std::string>{"name", "type", "at"}));
  EXPECT_EQ(keys(1), (std::vector<std::string>{"name", "type", "x"}));
  EXPECT_EQ(keys(2), (std::vector<std::string>{"name", "type", "axis", "direction"}));
  EXPECT_EQ(keys(3), (std::vector<std::string>{"name", "type"}));
  EXPECT_EQ(probes.at(0).at("name"), "pressure_0");
  EXPECT_EQ(probes.at(0).at("at"), SceneJson::array({0.5, 0.25}));
  EXPECT_EQ(probes.at(1).at("x"), 0.75);
  EXPECT_EQ(probes.at(2).at("axis"), "x");
  EXPECT_EQ(probes.at(2).at("direction"), "min");
  const SceneJson moved =
      scene_json(load_scene_from_string(scene, {"probes[0].at=[1.5, 0.75]"})).at("probes");
  EXPECT_EQ(moved.at(0).at("at"), SceneJson::array({1.5, 0.75}));
  EXPECT_EQ(moved.at(1), probes.at(1));
}

}  // namespace
}  // namespace floatsph
