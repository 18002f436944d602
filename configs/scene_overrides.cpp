#include "configs/scene_overrides.h"

#include <cctype>

#include "configs/config_error.h"

namespace floatsph {
namespace {

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& detail) {
  throw ConfigError(file, 0, key, detail, true, true);
}

// A copy of `node` made of fresh nodes, which carry no source mark.
YAML::Node unmarked_copy(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return YAML::Node(node.Scalar());
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const auto& item : node) out.push_back(unmarked_copy(item));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (auto it = node.begin(); it != node.end(); ++it) {
        out[it->first.Scalar()] = unmarked_copy(it->second);
      }
      return out;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

// Short forms a scene may use for a map ("scheme: paper" for
// "scheme: {preset: paper}"): the key the lone value stands for.
const char* shorthand_key(const std::string& key) {
  if (key == "scheme") return "preset";
  if (key == "viscosity" || key == "density_diffusion") return "model";
  if (key == "xsph" || key == "tensile_correction" || key == "collisions") return "enabled";
  return nullptr;
}

std::string step_text(const std::string& so_far, const KeyStep& step) {
  if (step.is_index && step.key.empty()) return so_far + "[" + std::to_string(step.index) + "]";
  return so_far.empty() ? step.key : so_far + "." + step.key;
}

void apply_one(YAML::Node& root, const std::string& text, const std::string& file) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail(file, text, "expected key.path=value (e.g. --set fluid.dp=0.01)");
  }
  const std::string path = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    fail(file, path, "cannot read the value '" + value_text + "': " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) {
    fail(file, path, "needs a value after '=' (e.g. --set fluid.dp=0.01)");
  }

  const std::vector<KeyStep> steps = parse_key_path(path, file);
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  YAML::Node current;
  current.reset(root);
  std::string so_far;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const KeyStep& step = steps[i];
    const bool last = i + 1 == steps.size();
    const std::string here = step_text(so_far, step);
    if (current.IsSequence()) {
      if (!step.is_index)
        fail(file, here, so_far + " is a list; use an index such as " + so_far + "[0]");
      if (step.index >= current.size()) {
        fail(file, here,
             "index " + std::to_string(step.index) + " is out of range (" + so_far + " has " +
                 std::to_string(current.size()) + " entries)");
      }
      if (last) {
        current[step.index] = unmarked_copy(value);
      } else {
        YAML::Node next = current[step.index];
        current.reset(next);
      }
    } else if (current.IsMap() || current.IsNull()) {
      if (step.is_index && step.key.empty()) {
        fail(file, here, (so_far.empty() ? std::string("the scene") : so_far) + " is not a list");
      }
      if (current.IsNull()) current = YAML::Node(YAML::NodeType::Map);
      if (last) {
        current[step.key] = unmarked_copy(value);
      } else {
        YAML::Node next = current[step.key];
        if (!next) {
          current[step.key] = YAML::Node(YAML::NodeType::Map);
        } else if (next.IsScalar() && shorthand_key(step.key)) {
          YAML::Node expanded(YAML::NodeType::Map);
          expanded[shorthand_key(step.key)] = unmarked_copy(next);
          current[step.key] = expanded;
        }
        next.reset(current[step.key]);
        current.reset(next);
      }
    } else {
      fail(file, here, so_far + " is a single value, not a map or a list");
    }
    so_far = here;
  }
}

}  // namespace

std::vector<KeyStep> parse_key_path(const std::string& path, const std::string& file) {
  std::vector<KeyStep> steps;
  std::size_t i = 0;
  std::string key;
  auto bad = [&](const std::string& why) { fail(file, path, "bad key path: " + why); };
  auto flush = [&]() {
    if (key.empty()) bad("empty key");
    KeyStep s{key, all_digits(key), all_digits(key) ? std::stoul(key) : 0};
    steps.push_back(s);
    key.clear();
  };
  while (i < path.size()) {
    const char c = path[i];
    if (c == '.') {
      if (!key.empty()) {
        flush();
      } else if (i == 0 || path[i - 1] != ']') {
        bad("empty key");
      }
      if (i + 1 == path.size()) bad("empty key at the end");
      ++i;
    } else if (c == '[') {
      if (!key.empty())
        flush();
      else if (steps.empty())
        bad("'[' must follow a key");
      const auto close = path.find(']', i);
      if (close == std::string::npos) bad("missing ']'");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (!all_digits(digits)) bad("index '" + digits + "' is not a number");
      steps.push_back(KeyStep{"", true, std::stoul(digits)});
      i = close + 1;
    } else {
      key += c;
      ++i;
    }
  }
  if (!key.empty()) flush();
  if (steps.empty()) bad("empty key");
  return steps;
}

void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides,
                     const std::string& file) {
  for (const auto& text : overrides) apply_one(root, text, file);
}

}  // namespace floatsph
