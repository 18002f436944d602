// OutValue: a small ordered tree (null, bool, integer, number, text, list,
// map) that the scene writers build once and print as JSON or YAML.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sph/real.h"

namespace floatsph {

class OutValue {
 public:
  enum class Kind { Null, Bool, Integer, Number, Text, List, Map };

  OutValue() = default;
  static OutValue boolean(bool v);
  static OutValue integer(long long v);
  static OutValue number(Real v);
  static OutValue text(std::string v);
  static OutValue list();
  static OutValue map();

  // Map: appends key -> value (keys keep their order). List: appends value.
  OutValue& add(std::string key, OutValue value);
  OutValue& push(OutValue value);

  Kind kind() const { return kind_; }
  // The scalar as written: "true", "12", "0.02" (shortest exact form), the text.
  std::string scalar() const;
  const std::vector<OutValue>& items() const { return items_; }
  const std::vector<std::pair<std::string, OutValue>>& fields() const { return fields_; }

  // Indented JSON; lists of scalars stay on one line.
  std::string to_json() const;
  // Block YAML; lists of scalars in flow style.
  std::string to_yaml() const;

 private:
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  long long integer_ = 0;
  Real number_ = 0;
  std::string text_;
  std::vector<OutValue> items_;
  std::vector<std::pair<std::string, OutValue>> fields_;
};

// Shortest text that reads back as exactly `v`.
std::string exact_number_text(Real v);

}  // namespace floatsph
