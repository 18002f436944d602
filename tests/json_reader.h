// JSON reading for the tests: nlohmann::json's strict RFC 8259 parser, which
// also refuses an object that names a key twice.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace floatsph::test {

using Json = nlohmann::json;

// Parses the whole of `text`; throws on anything that is not one JSON value
// or on a duplicate key.
inline Json parse_json(const std::string& text) {
  std::vector<std::set<std::string>> keys;  // the keys seen, per open object
  const Json::parser_callback_t refuse_duplicates = [&](int, Json::parse_event_t event,
                                                        Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    if (event == Json::parse_event_t::object_end) keys.pop_back();
    if (event == Json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
      throw std::runtime_error("not JSON: duplicate key " + parsed.get<std::string>());
    return true;
  };
  return Json::parse(text, refuse_duplicates);
}

}  // namespace floatsph::test
