// A small JSON builder for summary.json: objects keep insertion order,
// numbers are written in their shortest round-trip form, NaN and infinities
// as null.
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace floatsph {

class JsonValue;

// Text inserted verbatim as a value; the caller promises it is valid JSON.
struct RawJson {
  std::string text;
};

class JsonObject {
 public:
  // Sets `key`. A key already present keeps its place and gets the new value.
  JsonObject& set(std::string_view key, JsonValue value);

  bool contains(std::string_view key) const { return find(key) != nullptr; }
  const JsonValue* find(std::string_view key) const;
  std::size_t size() const;
  bool empty() const;

  // indent > 0: one member per line, nested levels indented by `indent`
  // spaces; indent <= 0: everything on one line.
  std::string to_string(int indent = 2) const;

  // to_string(indent) plus a final newline, written with write_file_atomically.
  void write(const std::filesystem::path& path, int indent = 2) const;

  const std::vector<std::pair<std::string, JsonValue>>& members() const { return members_; }

 private:
  std::vector<std::pair<std::string, JsonValue>> members_;
};

class JsonArray {
 public:
  JsonArray() = default;
  JsonArray(std::initializer_list<JsonValue> items);
  template <class T>
  explicit JsonArray(const std::vector<T>& items);

  JsonArray& push(JsonValue value);
  std::size_t size() const;
  bool empty() const;
  const std::vector<JsonValue>& items() const { return items_; }

  std::string to_string(int indent = 2) const;

 private:
  std::vector<JsonValue> items_;
};

class JsonValue {
 public:
  using Storage = std::variant<std::nullptr_t, bool, std::int64_t, std::uint64_t, double,
                               std::string, RawJson, JsonObject, JsonArray>;

  JsonValue() : value_(nullptr) {}
  JsonValue(std::nullptr_t) : value_(nullptr) {}
  JsonValue(bool b) : value_(b) {}
  template <class T>
  requires(std::is_integral_v<T> && !std::is_same_v<T, bool> && std::is_signed_v<T>) JsonValue(T v)
      : value_(static_cast<std::int64_t>(v)) {}
  template <class T>
  requires(std::is_integral_v<T> && !std::is_same_v<T, bool> && std::is_unsigned_v<T>)
      JsonValue(T v)
      : value_(static_cast<std::uint64_t>(v)) {}
  template <class T>
  requires std::is_floating_point_v<T> JsonValue(T v) : value_(static_cast<double>(v)) {}
  JsonValue(const char* s) : value_(std::string(s)) {}
  JsonValue(std::string s) : value_(std::move(s)) {}
  JsonValue(std::string_view s) : value_(std::string(s)) {}
  JsonValue(RawJson raw) : value_(std::move(raw)) {}
  JsonValue(JsonObject object) : value_(std::move(object)) {}
  JsonValue(JsonArray array) : value_(std::move(array)) {}

  const Storage& storage() const { return value_; }

  std::string to_string(int indent = 2) const;

  // Appends this value at nesting depth `depth` (used by the containers).
  void append_to(std::string& out, int indent, int depth) const;

 private:
  Storage value_;
};

// Defined here, where JsonValue is complete.
inline std::size_t JsonObject::size() const {
  return members_.size();
}
inline bool JsonObject::empty() const {
  return members_.empty();
}
inline std::size_t JsonArray::size() const {
  return items_.size();
}
inline bool JsonArray::empty() const {
  return items_.empty();
}

template <class T>
JsonArray::JsonArray(const std::vector<T>& items) {
  items_.reserve(items.size());
  for (const auto& item : items) items_.emplace_back(item);
}

// Appends `s` as a quoted JSON string with the required escapes.
void append_json_string(std::string& out, std::string_view s);

}  // namespace floatsph
