#include "configs/scene_writer.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <stdexcept>

namespace floatsph {
namespace {

// Shortest text that reads back as exactly `v`.
std::string exact_number_text(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

bool all_scalars(const SceneJson& list) {
  for (const auto& item : list) {
    if (item.is_structured()) return false;
  }
  return true;
}

// Block YAML; lists of scalars in flow style.
void write_yaml(const SceneJson& v, YAML::Emitter& out) {
  switch (v.type()) {
    case SceneJson::value_t::null:
    case SceneJson::value_t::discarded:
      out << YAML::Null;
      return;
    case SceneJson::value_t::boolean:
      out << (v.get<bool>() ? "true" : "false");
      return;
    case SceneJson::value_t::number_integer:
      out << std::to_string(v.get<long long>());
      return;
    case SceneJson::value_t::number_unsigned:
      out << std::to_string(v.get<unsigned long long>());
      return;
    case SceneJson::value_t::number_float:
      out << exact_number_text(v.get<double>());
      return;
    case SceneJson::value_t::string:
      out << v.get<std::string>();
      return;
    case SceneJson::value_t::binary:
      throw std::logic_error("binary value in a scene");
    case SceneJson::value_t::array:
      if (all_scalars(v)) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& item : v) write_yaml(item, out);
      out << YAML::EndSeq;
      return;
    case SceneJson::value_t::object:
      out << YAML::BeginMap;
      for (const auto& [key, value] : v.items()) {
        out << YAML::Key << key << YAML::Value;
        write_yaml(value, out);
      }
      out << YAML::EndMap;
      return;
  }
}

}  // namespace

SceneJson scene_json(const SceneConfig& scene) {
  return scene_tree(scene, TreeMode::Resolved);
}

std::string scene_to_json(const SceneConfig& scene) {
  return scene_json(scene).dump(2) + "\n";
}

std::string scene_to_yaml(const SceneConfig& scene) {
  YAML::Emitter out;
  write_yaml(scene_tree(scene, TreeMode::Reloadable), out);
  return std::string(out.c_str()) + "\n";
}

}  // namespace floatsph
