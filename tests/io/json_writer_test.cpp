#include "sph/io/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "tests/io/temp_dir.h"

namespace floatsph {
namespace {

TEST(JsonWriter, ScalarsCompact) {
  JsonObject o;
  o.set("status", "ok")
      .set("steps", 1200)
      .set("big", std::uint64_t{18446744073709551615u})
      .set("neg", std::int64_t{-9007199254740993})
      .set("sim_time", 0.1)
      .set("flag", true)
      .set("off", false)
      .set("nothing", nullptr);
  EXPECT_EQ(o.to_string(0),
            "{\"status\":\"ok\",\"steps\":1200,\"big\":18446744073709551615,"
            "\"neg\":-9007199254740993,\"sim_time\":0.1,\"flag\":true,\"off\":false,"
            "\"nothing\":null}");
}

TEST(JsonWriter, StringEscaping) {
  JsonObject o;
  o.set("q", "say \"hi\"");
  o.set("b", "C:\\path");
  o.set("n", "line1\nline2\r\t");
  o.set("c", std::string("\x01\x1f\b\f", 4));
  o.set("u", "d\xc3\xa9j\xc3\xa0");  // UTF-8 passes through
  o.set("key \"quoted\"", 1);
  EXPECT_EQ(o.to_string(0),
            "{\"q\":\"say \\\"hi\\\"\",\"b\":\"C:\\\\path\",\"n\":\"line1\\nline2\\r\\t\","
            "\"c\":\"\\u0001\\u001f\\b\\f\",\"u\":\"d\xc3\xa9j\xc3\xa0\","
            "\"key \\\"quoted\\\"\":1}");
  std::string nul_inside("a\0b", 3);
  JsonObject z;
  z.set("z", nul_inside);
  EXPECT_EQ(z.to_string(0), "{\"z\":\"a\\u0000b\"}");
}

TEST(JsonWriter, NumbersRoundTripAndNonFiniteIsNull) {
  const double values[] = {0.1, 1e-300, 123456.789012345, 1.0 / 3.0, -6.02214076e23};
  for (double v : values) {
    JsonObject o;
    o.set("v", v);
    const std::string s = o.to_string(0);
    ASSERT_EQ(s.substr(0, 5), "{\"v\":");
    EXPECT_EQ(std::strtod(s.c_str() + 5, nullptr), v) << s;
  }
  JsonObject o;
  o.set("nan", std::nan(""))
      .set("inf", std::numeric_limits<double>::infinity())
      .set("ninf", -std::numeric_limits<double>::infinity())
      .set("f", 2.5f);
  EXPECT_EQ(o.to_string(0), "{\"nan\":null,\"inf\":null,\"ninf\":null,\"f\":2.5}");
}

TEST(JsonWriter, InsertionOrderAndReplace) {
  JsonObject o;
  o.set("z", 1).set("a", 2).set("m", 3);
  o.set("a", "two");
  EXPECT_EQ(o.to_string(0), "{\"z\":1,\"a\":\"two\",\"m\":3}");
  EXPECT_EQ(o.size(), 3u);
  EXPECT_TRUE(o.contains("m"));
  EXPECT_FALSE(o.contains("q"));
  ASSERT_NE(o.find("z"), nullptr);
  EXPECT_EQ(std::get<std::int64_t>(o.find("z")->storage()), 1);
}

TEST(JsonWriter, NestingPretty) {
  JsonObject particles;
  particles.set("fluid", 100).set("wall", 20).set("body", 5);
  JsonObject scene;
  scene.set("dp", 0.01).set("empty", JsonObject{}).set("list", JsonArray{});
  JsonObject o;
  o.set("status", "ok")
      .set("particles", particles)
      .set("gravity", JsonArray{0.0, 0.0, -9.81})
      .set("names", JsonArray(std::vector<std::string>{"a", "b"}))
      .set("scene", scene)
      .set("raw", RawJson{"[1,{\"x\":2}]"});
  EXPECT_EQ(o.to_string(2),
            "{\n"
            "  \"status\": \"ok\",\n"
            "  \"particles\": {\n"
            "    \"fluid\": 100,\n"
            "    \"wall\": 20,\n"
            "    \"body\": 5\n"
            "  },\n"
            "  \"gravity\": [\n"
            "    0,\n"
            "    0,\n"
            "    -9.81\n"
            "  ],\n"
            "  \"names\": [\n"
            "    \"a\",\n"
            "    \"b\"\n"
            "  ],\n"
            "  \"scene\": {\n"
            "    \"dp\": 0.01,\n"
            "    \"empty\": {},\n"
            "    \"list\": []\n"
            "  },\n"
            "  \"raw\": [1,{\"x\":2}]\n"
            "}");
  EXPECT_EQ(JsonObject{}.to_string(2), "{}");
}

TEST(JsonWriter, WriteFile) {
  test::TempDir dir;
  JsonObject o;
  o.set("status", "error").set("message", "went unstable at t=0.5");
  o.write(dir / "summary.json");
  EXPECT_EQ(test::read_file(dir / "summary.json"),
            "{\n  \"status\": \"error\",\n  \"message\": \"went unstable at t=0.5\"\n}\n");
  EXPECT_EQ(test::count_entries(dir.path()), 1u);
}

}  // namespace
}  // namespace floatsph
