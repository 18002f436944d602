// README.md's key tables list every key the option table declares
// (configs/scene_options.h) and every key of the list sections' entry tables
// (configs/entry_options.h).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "configs/entry_options.h"
#include "configs/scene_options.h"

namespace floatsph {
namespace {

std::string read_readme() {
  std::ifstream in(std::string(FLOATSPH_SOURCE_DIR) + "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct ReadmeRow {
  std::string key;   // the first cell without its backquotes
  std::string line;  // the whole row
};

// The table rows under the "###" heading that names `section` in backquotes,
// up to the next heading.
std::vector<ReadmeRow> section_rows(const std::string& readme, const std::string& section) {
  std::vector<ReadmeRow> rows;
  std::istringstream in(readme);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      inside = line.rfind("### ", 0) == 0 && line.find("`" + section + "`") != std::string::npos;
      continue;
    }
    if (!inside || line.rfind("| `", 0) != 0) continue;
    const auto end = line.find('`', 3);
    if (end != std::string::npos) rows.push_back({line.substr(3, end - 3), line});
  }
  return rows;
}

// Keys of the option table that README.md does not list. A key is listed by
// a row of its section's table named by the key below the section
// ("viscosity.alpha") or in full ("coupling.force"), or, for a key of a map
// written as `{enabled, epsilon}`, by its parent's row naming it.
std::vector<std::string> missing_keys(const std::string& readme) {
  std::vector<std::string> missing;
  for (const auto& option : scene_options()) {
    const std::string key(option.key);
    const auto dot = key.find('.');
    if (option.kind == OptionKind::Derived || dot == std::string::npos) continue;
    const std::string section = key.substr(0, dot), below = key.substr(dot + 1);
    const std::string name(option_name(option));
    const std::string parent_below =
        below.size() > name.size() ? below.substr(0, below.size() - name.size() - 1) : "";
    bool listed = false;
    for (const auto& row : section_rows(readme, section)) {
      if (row.key == below || row.key == key) listed = true;
      const bool parent_row = !parent_below.empty() &&
                              (row.key == parent_below || row.key == section + "." + parent_below);
      if (parent_row && row.line.find("{") != std::string::npos &&
          (row.line.find("{" + name + ",") != std::string::npos ||
           row.line.find("{" + name + "}") != std::string::npos ||
           row.line.find(", " + name + ",") != std::string::npos ||
           row.line.find(", " + name + "}") != std::string::npos)) {
        listed = true;
      }
    }
    if (!listed) missing.push_back(key);
  }
  // An entry key ("moorings[].k1") is listed by a row named by its key in
  // the list section's table (### `moorings`: | `k1` |).
  for (const std::string_view entry_key : entry_option_keys()) {
    const std::string key(entry_key);
    const std::string section = key.substr(0, key.find('['));
    const std::string name(entry_option_below(entry_key));
    bool listed = false;
    for (const auto& row : section_rows(readme, section)) listed = listed || row.key == name;
    if (!listed) missing.push_back(key);
  }
  return missing;
}

TEST(ReadmeKeys, EveryDeclaredKeyIsInTheReadme) {
  const std::string readme = read_readme();
  ASSERT_FALSE(readme.empty()) << "README.md not found in " << FLOATSPH_SOURCE_DIR;
  EXPECT_EQ(missing_keys(readme), std::vector<std::string>{});
}

TEST(ReadmeKeys, TheTableIsWalkedWhole) {
  // The sections the table declares, so that the check above covers them.
  int scheme = 0, time = 0, fluid = 0, domain = 0, output = 0, coupling = 0, collisions = 0,
      waves = 0;
  for (const auto& option : scene_options()) {
    const std::string key(option.key);
    scheme += key.rfind("scheme.", 0) == 0;
    time += key.rfind("time.", 0) == 0;
    fluid += key.rfind("fluid.", 0) == 0;
    domain += key.rfind("domain.", 0) == 0;
    output += key.rfind("output.", 0) == 0;
    coupling += key.rfind("coupling.", 0) == 0;
    collisions += key.rfind("collisions.", 0) == 0;
    waves += key.rfind("waves.", 0) == 0;
  }
  EXPECT_EQ(scheme, 32);
  EXPECT_EQ(time, 6);
  EXPECT_EQ(fluid, 5);
  EXPECT_EQ(domain, 8);  // tank, its min/max/open_top/layers, walls, bounds_margin, outflow
  EXPECT_EQ(output, 2);
  // interval_steps, force, body_substeps, engine, added_mass 4 (the group,
  // model, coefficient, memory), exclude_fluid
  EXPECT_EQ(coupling, 9);
  EXPECT_EQ(collisions, 1);
  EXPECT_EQ(waves, 11);  // paddle, type, hinge, depth, height, period, ramp, second_order, file,
                         // absorption, probe_distance
  // The list sections' entry tables.
  int probes = 0, bodies = 0, moorings = 0, joints = 0, zones = 0;
  for (const std::string_view key : entry_option_keys()) {
    probes += key.rfind("probes[].", 0) == 0;
    bodies += key.rfind("bodies[].", 0) == 0;
    moorings += key.rfind("moorings[].", 0) == 0;
    joints += key.rfind("joints[].", 0) == 0;
    zones += key.rfind("damping_zones[].", 0) == 0;
  }
  EXPECT_EQ(probes, 7);     // name, type, at, x, y, axis, direction
  EXPECT_EQ(bodies, 18);    // name, shape, position, angle_deg, orientation, density, mass,
                            // center_of_mass, inertia, motion, velocity, angular_velocity,
                            // prescribed, dofs, contact.restitution, contact.friction,
                            // shell.placement, shell.layers
  EXPECT_EQ(moorings, 28);  // name, body, anchor, fairlead, law, k1, k2, d1, rest_length,
                            // damping, two_sided; lumped: segments, length, diameter,
                            // mass_per_length, ea, axial_damping, damping_ratio, cd_normal,
                            // cd_axial, ca_normal, ca_axial, start, seabed.level,
                            // seabed.stiffness, seabed.damping, seabed.friction,
                            // seabed.friction_velocity
  EXPECT_EQ(joints, 9);     // name, type, body, other, pivot, axis, stiffness, damping,
                            // rest_angle_deg
  EXPECT_EQ(zones, 3);      // start, end, strength
  EXPECT_EQ(entry_option_keys().size(), 65u);  // 45 + 17 lumped mooring + 3 damping zone
}

// The check fails when a row is deleted: README without one row each of a
// scheme key, a key of a switch map, a coupling key, a point, a list, a
// probe key, a mooring key and a joint key.
TEST(ReadmeKeys, ADeletedRowIsReported) {
  std::string readme = read_readme();
  auto erase_row = [&](const std::string& start) {
    const auto at = readme.find(start);
    ASSERT_NE(at, std::string::npos) << start;
    readme.erase(at, readme.find('\n', at) + 1 - at);
  };
  erase_row("| `viscosity.nu` |");
  erase_row("| `dt_max` |");
  erase_row("| `coupling.engine` |");
  erase_row("| `tank.max` |");
  erase_row("| `fields` |");
  erase_row("| `at` |");
  erase_row("| `d1` |");
  erase_row("| `seabed.friction` |");
  erase_row("| `rest_angle_deg` |");
  EXPECT_EQ(
      missing_keys(readme),
      (std::vector<std::string>{"time.dt_max", "domain.tank.max", "scheme.viscosity.nu",
                                "output.fields", "coupling.engine", "probes[].at", "moorings[].d1",
                                "moorings[].seabed.friction", "joints[].rest_angle_deg"}));
  // A joint's `damping` is not listed by the moorings table's `damping`.
  std::string no_joint_damping = read_readme();
  const std::string joint_damping = "| `damping` | number | `0` | ≥ 0 | N·m·s/rad |";
  const auto joint_row = no_joint_damping.find(joint_damping);
  ASSERT_NE(joint_row, std::string::npos);
  no_joint_damping.erase(joint_row, joint_damping.size() + 1);
  EXPECT_EQ(missing_keys(no_joint_damping), std::vector<std::string>{"joints[].damping"});
  // A switch map's key is listed through its parent's `{enabled, epsilon}`.
  std::string no_epsilon = read_readme();
  const std::string xsph_type = "bool or `{enabled, epsilon}` | off, 0.5";
  const auto at = no_epsilon.find(xsph_type);
  ASSERT_NE(at, std::string::npos);
  no_epsilon.replace(at, xsph_type.size(), "bool or `{enabled}` | off, 0.5");
  EXPECT_EQ(missing_keys(no_epsilon), std::vector<std::string>{"scheme.xsph.epsilon"});
}

}  // namespace
}  // namespace floatsph
