#include "configs/out_value.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace floatsph {
namespace {

bool is_scalar(const OutValue& v) {
  return v.kind() != OutValue::Kind::List && v.kind() != OutValue::Kind::Map;
}

bool all_scalars(const OutValue& v) {
  for (const auto& item : v.items()) {
    if (!is_scalar(item)) return false;
  }
  return true;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

void write_json(const OutValue& v, int depth, std::string& out) {
  const std::string pad(2 * (depth + 1), ' ');
  const std::string close_pad(2 * depth, ' ');
  switch (v.kind()) {
    case OutValue::Kind::Null:
      out += "null";
      return;
    case OutValue::Kind::Text:
      out += json_string(v.scalar());
      return;
    case OutValue::Kind::Bool:
    case OutValue::Kind::Integer:
    case OutValue::Kind::Number:
      out += v.scalar();
      return;
    case OutValue::Kind::List: {
      if (v.items().empty()) {
        out += "[]";
        return;
      }
      const bool inline_list = all_scalars(v);
      out += inline_list ? "[" : "[\n";
      for (std::size_t i = 0; i < v.items().size(); ++i) {
        if (!inline_list) out += pad;
        write_json(v.items()[i], depth + 1, out);
        if (i + 1 < v.items().size()) out += inline_list ? ", " : ",\n";
      }
      out += inline_list ? "]" : "\n" + close_pad + "]";
      return;
    }
    case OutValue::Kind::Map: {
      if (v.fields().empty()) {
        out += "{}";
        return;
      }
      out += "{\n";
      for (std::size_t i = 0; i < v.fields().size(); ++i) {
        out += pad + json_string(v.fields()[i].first) + ": ";
        write_json(v.fields()[i].second, depth + 1, out);
        out += i + 1 < v.fields().size() ? ",\n" : "\n";
      }
      out += close_pad + "}";
      return;
    }
  }
}

void write_yaml(const OutValue& v, YAML::Emitter& out) {
  switch (v.kind()) {
    case OutValue::Kind::Null:
      out << YAML::Null;
      return;
    case OutValue::Kind::Text:
      out << v.scalar();
      return;
    case OutValue::Kind::Bool:
    case OutValue::Kind::Integer:
    case OutValue::Kind::Number:
      out << v.scalar();
      return;
    case OutValue::Kind::List:
      if (all_scalars(v)) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& item : v.items()) write_yaml(item, out);
      out << YAML::EndSeq;
      return;
    case OutValue::Kind::Map:
      out << YAML::BeginMap;
      for (const auto& [key, value] : v.fields()) {
        out << YAML::Key << key << YAML::Value;
        write_yaml(value, out);
      }
      out << YAML::EndMap;
      return;
  }
}

}  // namespace

std::string exact_number_text(Real v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

OutValue OutValue::boolean(bool v) {
  OutValue out;
  out.kind_ = Kind::Bool;
  out.bool_ = v;
  return out;
}

OutValue OutValue::integer(long long v) {
  OutValue out;
  out.kind_ = Kind::Integer;
  out.integer_ = v;
  return out;
}

OutValue OutValue::number(Real v) {
  OutValue out;
  out.kind_ = std::isfinite(v) ? Kind::Number : Kind::Null;
  out.number_ = v == 0 ? 0.0 : v;  // no "-0"
  return out;
}

OutValue OutValue::text(std::string v) {
  OutValue out;
  out.kind_ = Kind::Text;
  out.text_ = std::move(v);
  return out;
}

OutValue OutValue::list() {
  OutValue out;
  out.kind_ = Kind::List;
  return out;
}

OutValue OutValue::map() {
  OutValue out;
  out.kind_ = Kind::Map;
  return out;
}

OutValue& OutValue::add(std::string key, OutValue value) {
  fields_.emplace_back(std::move(key), std::move(value));
  return *this;
}

OutValue& OutValue::push(OutValue value) {
  items_.push_back(std::move(value));
  return *this;
}

std::string OutValue::scalar() const {
  switch (kind_) {
    case Kind::Bool:
      return bool_ ? "true" : "false";
    case Kind::Integer:
      return std::to_string(integer_);
    case Kind::Number:
      return exact_number_text(number_);
    case Kind::Text:
      return text_;
    default:
      return "";
  }
}

std::string OutValue::to_json() const {
  std::string out;
  write_json(*this, 0, out);
  return out + "\n";
}

std::string OutValue::to_yaml() const {
  YAML::Emitter out;
  write_yaml(*this, out);
  return std::string(out.c_str()) + "\n";
}

}  // namespace floatsph
