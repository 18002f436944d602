#include "sph/io/pvd_writer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>

#include "tests/io/temp_dir.h"

namespace floatsph {
namespace {

TEST(PvdWriter, ListsEntriesInOrder) {
  test::TempDir dir;
  const auto pvd = dir / "particles.pvd";
  PvdCollection collection(pvd);
  collection.add(0.0, "particles/particles_000000.vtu");
  EXPECT_NE(test::read_file(pvd).find("particles_000000.vtu"), std::string::npos);
  collection.add(0.1, "particles/particles_000001.vtu");
  collection.add(0.30000000000000004, "particles/a&b.vtu");
  EXPECT_EQ(collection.entries().size(), 3u);

  const std::string text = test::read_file(pvd);
  EXPECT_EQ(text, collection.to_string());
  EXPECT_NE(text.find("type=\"Collection\""), std::string::npos);
  const std::regex tag("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"/>");
  std::vector<std::pair<double, std::string>> found;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator();
       ++it) {
    found.emplace_back(std::strtod((*it)[1].str().c_str(), nullptr), (*it)[2]);
  }
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].first, 0.0);
  EXPECT_EQ(found[0].second, "particles/particles_000000.vtu");
  EXPECT_EQ(found[1].first, 0.1);
  EXPECT_EQ(found[1].second, "particles/particles_000001.vtu");
  EXPECT_EQ(found[2].first, 0.30000000000000004);
  EXPECT_EQ(found[2].second, "particles/a&amp;b.vtu");
  EXPECT_EQ(test::count_entries(dir.path()), 1u);
}

}  // namespace
}  // namespace floatsph
