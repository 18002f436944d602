// Typed, checked access to a YAML tree: every value knows its key path and
// line, and every failure is a ConfigError that names both. Internal to
// configs/ (the only place that includes yaml-cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "configs/config_enums.h"
#include "configs/edit_distance.h"
#include "configs/source_map.h"
#include "sph/real.h"

namespace floatsph {

// "a, b, c"
std::string join_words(const std::vector<std::string>& words);

// One YAML value with its key path ("fluid.blocks[0].box.min").
class Field {
 public:
  Field(YAML::Node node, std::string path, SourceMap& source);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  SourceMap& source() const { return *source_; }
  int line() const { return line_; }
  bool from_override() const { return from_override_; }

  bool is_null() const { return node_.IsNull(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }

  [[noreturn]] void fail(const std::string& detail) const;
  // fail(rule + " (got VALUE)") unless ok.
  void require(bool ok, const std::string& rule) const;
  // The value as written, for messages.
  std::string shown() const;

  Real real() const;  // a finite number
  int integer() const;
  long long integer64() const;
  bool boolean() const;
  std::string text() const;  // any scalar
  template <class E>
  E choice() const;
  // A point or vector in the scene's dimension: [x, z] in 2D -> (x, 0, z),
  // [x, y, z] in 3D.
  Vec3 point(int dimension) const;
  std::vector<Vec3> points(int dimension) const;  // a list of points
  std::vector<Real> numbers() const;              // a list of numbers
  std::vector<Field> items() const;               // a list; paths "path[i]"

 private:
  YAML::Node node_;
  std::string path_;
  SourceMap* source_;
  int line_ = 0;
  bool from_override_ = false;
};

// A YAML map whose keys are checked against the allowed ones on construction:
// unknown keys fail with the nearest valid key suggested. A null value reads
// as an empty map.
class MapReader {
 public:
  MapReader(const Field& self, std::vector<std::string> allowed);

  const Field& self() const { return self_; }
  bool has(std::string_view key) const;
  Field at(std::string_view key) const;        // a key that has()
  Field required(std::string_view key) const;  // fails when missing
  std::optional<Field> find(std::string_view key) const;

  Real real(std::string_view key, Real fallback) const;
  int integer(std::string_view key, int fallback) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string text(std::string_view key, const std::string& fallback) const;
  template <class E>
  E choice(std::string_view key, E fallback) const {
    auto f = find(key);
    return f ? f->choice<E>() : fallback;
  }
  Vec3 point(std::string_view key, int dimension, const Vec3& fallback) const;

  // Fails on the first present key not in `used`: "key 'K' does not apply
  // to WHY (it takes: ...)".
  void only(const std::vector<std::string>& used, const std::string& why) const;
  // Fails if `key` is present: "KEY: DETAIL".
  void forbid(std::string_view key, const std::string& detail) const;
  // Fails if both are present.
  void exclusive(std::string_view a, std::string_view b) const;

  std::vector<std::string> keys() const;

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };
  const Entry* entry(std::string_view key) const;
  std::string where() const;

  Field self_;
  std::vector<Entry> entries_;
};

// Fails with "unknown value 'X' (allowed: a, b); did you mean 'a'?".
[[noreturn]] void fail_choice(const Field& field, const std::string& value,
                              const std::vector<std::string>& allowed);

template <class E>
E Field::choice() const {
  if (!is_scalar())
    fail("expected one of " + join_words(enum_names<E>()) + " (got " + shown() + ")");
  const std::string value = node_.Scalar();
  if (auto v = enum_from_name<E>(value)) return *v;
  fail_choice(*this, value, enum_names<E>());
}

}  // namespace floatsph
