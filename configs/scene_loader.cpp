#include "configs/scene_loader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "configs/scene_overrides.h"
#include "configs/scene_resolve.h"
#include "configs/scene_sections.h"
#include "configs/scene_validator.h"
#include "configs/scene_warnings.h"
#include "configs/scheme_presets.h"

namespace floatsph {
namespace {

std::string file_stem(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  return stem.empty() ? std::string("scene") : stem;
}

YAML::Node parse(const std::string& text, const std::string& source_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for it is "bad file".
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    throw ConfigError(source_name, line, "",
                      "malformed YAML: lists or maps nested " + std::to_string(e.depth()) +
                          " deep, more than the parser takes",
                      false);
  } catch (const YAML::ParserException& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const std::string column =
        e.mark.is_null() ? "" : " (column " + std::to_string(e.mark.column + 1) + ")";
    throw ConfigError(source_name, line, "", "malformed YAML: " + e.msg + column, false);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name, 0, "", std::string("malformed YAML: ") + e.what(), false);
  }
}

SceneConfig read_scene(const YAML::Node& root, SourceMap& source, const std::string& default_name) {
  Field top(root, "", source);
  if (root.IsNull() || (root.IsMap() && root.size() == 0)) {
    throw ConfigError(source.file(), 0, "", "the scene is empty (expected a map of scene keys)",
                      false);
  }
  MapReader m(
      top, {"name", "dimension", "gravity", "time", "fluid", "domain", "scheme", "probes", "output",
            "bodies", "moorings", "joints", "coupling", "collisions", "waves", "damping_zones"});
  SceneConfig s;
  const Field dimension = m.required("dimension");
  s.dimension = dimension.integer();
  dimension.require(s.dimension == 2 || s.dimension == 3, "must be 2 or 3");
  const int dim = s.dimension;

  s.name = m.text("name", default_name);
  if (auto f = m.find("name")) f->require(!s.name.empty(), "must not be empty");
  s.gravity = m.point("gravity", dim, Vec3(0, 0, -9.81));

  s.scheme = read_scheme(m.find("scheme"), dim);
  s.time = read_time(m.required("time"));
  s.domain = read_domain(m.required("domain"), dim);
  s.fluid = read_fluid(m.required("fluid"), dim);
  if (auto f = m.find("probes")) s.probes = read_probes(*f, s);
  if (auto f = m.find("output")) s.output = read_output(*f);
  if (auto f = m.find("bodies")) s.bodies = read_bodies(*f, s);
  if (auto f = m.find("moorings")) s.moorings = read_moorings(*f, s);
  if (auto f = m.find("joints")) s.joints = read_joints(*f, s);
  s.coupling = coupling_preset(s.scheme.preset);
  if (auto f = m.find("coupling")) s.coupling = read_coupling(*f, s.coupling);
  if (auto f = m.find("collisions")) s.collisions = read_collisions(*f);
  if (auto f = m.find("waves")) read_waves(*f, s);
  if (auto f = m.find("damping_zones")) s.damping_zones = read_damping_zones(*f, s);

  resolve_scene(s, source);
  validate_scene(s, source);
  s.warnings = scene_warnings(s, source);
  return s;
}

SceneConfig load_tree(YAML::Node root, const std::vector<std::string>& overrides,
                      const std::string& source_name, const std::string& default_name) {
  apply_overrides(root, overrides, source_name);
  SourceMap source(source_name);
  SceneConfig scene = read_scene(root, source, default_name);
  scene.overrides = overrides;
  return scene;
}

}  // namespace

SceneConfig load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path, 0, "", "is a directory, not a scene file", false);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const bool exists = std::filesystem::exists(path, ec);
    throw ConfigError(path, 0, "", exists ? "cannot read the scene file" : "no such scene file",
                      false);
  }
  std::ostringstream text;
  text << in.rdbuf();
  SceneConfig scene = load_tree(parse(text.str(), path), overrides, path, file_stem(path));
  scene.source_file = path;
  return scene;
}

SceneConfig load_scene_from_string(const std::string& yaml_text,
                                   const std::vector<std::string>& overrides,
                                   const std::string& source_name) {
  return load_tree(parse(yaml_text, source_name), overrides, source_name, file_stem(source_name));
}

}  // namespace floatsph
