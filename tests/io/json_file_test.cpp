// write_json_file: summary.json's numbers read back exactly, non-finite
// values become null, keys keep their order, and the file is written whole.
#include "sph/io/json_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "tests/io/temp_dir.h"
#include "tests/json_reader.h"

namespace floatsph {
namespace {

using nlohmann::ordered_json;

ordered_json write_and_read(const test::TempDir& dir, const ordered_json& j) {
  write_json_file(dir / "summary.json", j);
  return ordered_json::parse(test::read_file(dir / "summary.json"));
}

TEST(JsonFile, NumbersRoundTripExactly) {
  test::TempDir dir;
  const double values[] = {0.1, 1e-300, 123456.789012345,       1.0 / 3.0,       -6.02214076e23,
                           0.0, 5e-324, 1.7976931348623157e308, 2.0 / 3.0 * 1e-7};
  ordered_json j;
  for (double v : values) j["values"].push_back(v);
  j["big"] = std::uint64_t{18446744073709551615u};
  j["neg"] = std::int64_t{-9007199254740993};
  const ordered_json back = write_and_read(dir, j);
  for (std::size_t k = 0; k < std::size(values); ++k)
    EXPECT_EQ(back["values"][k].get<double>(), values[k]) << k;
  EXPECT_EQ(back["big"].get<std::uint64_t>(), 18446744073709551615u);
  EXPECT_EQ(back["neg"].get<std::int64_t>(), -9007199254740993);
}

TEST(JsonFile, NonFiniteIsNull) {
  test::TempDir dir;
  ordered_json j;
  j["nan"] = std::nan("");
  j["inf"] = std::numeric_limits<double>::infinity();
  j["ninf"] = -std::numeric_limits<double>::infinity();
  const ordered_json back = write_and_read(dir, j);
  EXPECT_TRUE(back["nan"].is_null());
  EXPECT_TRUE(back["inf"].is_null());
  EXPECT_TRUE(back["ninf"].is_null());
}

TEST(JsonFile, KeyOrderAndTextAsWritten) {
  test::TempDir dir;
  ordered_json j;
  j["status"] = "error";
  j["message"] = "went unstable at t=0.5";
  j["zeta"] = 1;
  j["alpha"] = {{"fluid", 100}, {"wall", 20}};
  write_json_file(dir / "summary.json", j);
  EXPECT_EQ(test::read_file(dir / "summary.json"),
            "{\n  \"status\": \"error\",\n  \"message\": \"went unstable at t=0.5\",\n"
            "  \"zeta\": 1,\n  \"alpha\": {\n    \"fluid\": 100,\n    \"wall\": 20\n  }\n}\n");
  EXPECT_EQ(test::count_entries(dir.path()), 1u);  // no temporary file left
}

TEST(JsonFile, EscapesAndInvalidUtf8DoNotBreakTheFile) {
  test::TempDir dir;
  ordered_json j;
  j["q"] = "say \"hi\" C:\\path\nline2\t";
  j["bad"] = std::string(
      "a\xff"
      "b");  // not UTF-8: replaced, not thrown
  const ordered_json back = write_and_read(dir, j);
  EXPECT_EQ(back["q"].get<std::string>(), "say \"hi\" C:\\path\nline2\t");
  EXPECT_EQ(back["bad"].get<std::string>(),
            "a\xef\xbf\xbd"
            "b");
}

// The tests' reader (tests/json_reader.h) is strict: a key named twice in one
// object, or text after the value, is not JSON.
TEST(JsonFile, TestReaderIsStrict) {
  EXPECT_EQ(test::parse_json(R"({"a": {"b": 1}, "c": {"b": 2}})").at("c").at("b"), 2);
  EXPECT_THROW(test::parse_json(R"({"a": 1, "a": 2})"), std::runtime_error);
  EXPECT_THROW(test::parse_json(R"({"x": {"a": 1, "a": 2}})"), std::runtime_error);
  EXPECT_THROW(test::parse_json(R"({"a": 1} x)"), nlohmann::json::parse_error);
  EXPECT_THROW(test::parse_json(R"({"a": 01})"), nlohmann::json::parse_error);
}

}  // namespace
}  // namespace floatsph
