#include "sph/io/json_writer.h"

#include <charconv>
#include <cmath>

#include "sph/io/atomic_file.h"
#include "sph/io/number_format.h"

namespace floatsph {
namespace {

void newline(std::string& out, int indent, int depth) {
  if (indent <= 0) return;
  out += '\n';
  out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(depth), ' ');
}

template <class Integer>
void append_integer(std::string& out, Integer v) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

void append_object(std::string& out, const JsonObject& object, int indent, int depth) {
  if (object.empty()) {
    out += "{}";
    return;
  }
  out += '{';
  bool first = true;
  for (const auto& [key, value] : object.members()) {
    if (!first) out += ',';
    first = false;
    newline(out, indent, depth + 1);
    append_json_string(out, key);
    out += indent > 0 ? ": " : ":";
    value.append_to(out, indent, depth + 1);
  }
  newline(out, indent, depth);
  out += '}';
}

void append_array(std::string& out, const JsonArray& array, int indent, int depth) {
  if (array.empty()) {
    out += "[]";
    return;
  }
  out += '[';
  bool first = true;
  for (const auto& item : array.items()) {
    if (!first) out += ',';
    first = false;
    newline(out, indent, depth + 1);
    item.append_to(out, indent, depth + 1);
  }
  newline(out, indent, depth);
  out += ']';
}

}  // namespace

void append_json_string(std::string& out, std::string_view s) {
  static constexpr char hex[] = "0123456789abcdef";
  out += '"';
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 0xf];
        } else {
          out += ch;  // UTF-8 passes through unchanged
        }
    }
  }
  out += '"';
}

JsonObject& JsonObject::set(std::string_view key, JsonValue value) {
  for (auto& member : members_) {
    if (member.first == key) {
      member.second = std::move(value);
      return *this;
    }
  }
  members_.emplace_back(std::string(key), std::move(value));
  return *this;
}

const JsonValue* JsonObject::find(std::string_view key) const {
  for (const auto& member : members_) {
    if (member.first == key) return &member.second;
  }
  return nullptr;
}

std::string JsonObject::to_string(int indent) const {
  std::string out;
  append_object(out, *this, indent, 0);
  return out;
}

void JsonObject::write(const std::filesystem::path& path, int indent) const {
  std::string text = to_string(indent);
  text += '\n';
  write_file_atomically(path, text);
}

JsonArray::JsonArray(std::initializer_list<JsonValue> items) : items_(items) {}

JsonArray& JsonArray::push(JsonValue value) {
  items_.push_back(std::move(value));
  return *this;
}

std::string JsonArray::to_string(int indent) const {
  std::string out;
  append_array(out, *this, indent, 0);
  return out;
}

std::string JsonValue::to_string(int indent) const {
  std::string out;
  append_to(out, indent, 0);
  return out;
}

void JsonValue::append_to(std::string& out, int indent, int depth) const {
  struct Visitor {
    std::string& out;
    int indent;
    int depth;
    void operator()(std::nullptr_t) const { out += "null"; }
    void operator()(bool b) const { out += b ? "true" : "false"; }
    void operator()(std::int64_t v) const { append_integer(out, v); }
    void operator()(std::uint64_t v) const { append_integer(out, v); }
    void operator()(double v) const {
      if (std::isfinite(v)) {
        append_double(out, v);
      } else {
        out += "null";
      }
    }
    void operator()(const std::string& s) const { append_json_string(out, s); }
    void operator()(const RawJson& raw) const { out += raw.text; }
    void operator()(const JsonObject& o) const { append_object(out, o, indent, depth); }
    void operator()(const JsonArray& a) const { append_array(out, a, indent, depth); }
  };
  std::visit(Visitor{out, indent, depth}, value_);
}

}  // namespace floatsph
