// Every scene shipped in configs/ (and configs/paper/ when present) passes
// `floatsph check`. The files are found when the test runs, so a new scene
// is covered without editing this test.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "integration_util.h"

namespace floatsph::integration {
namespace {

std::vector<fs::path> shipped_scenes() {
  std::vector<fs::path> files;
  for (const fs::path& dir : {source_dir() / "configs", source_dir() / "configs" / "paper"}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      const auto ext = e.path().extension();
      if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ShippedScenes, AllPassCheck) {
  const auto files = shipped_scenes();
  // At least the four scenes of issue 2, item 11.
  for (const char* name :
       {"dam_break_2d.yaml", "dam_break_3d.yaml", "still_water_2d.yaml", "still_water_3d.yaml"})
    EXPECT_TRUE(std::find(files.begin(), files.end(), scene_file(name)) != files.end()) << name;
  TempDir tmp;
  for (const auto& f : files) {
    const CommandResult r = run_floatsph({"check", f.string()}, tmp.path());
    std::printf("[ measured ] check %s: exit %d\n%s", fs::relative(f, source_dir()).c_str(),
                r.exit_code, r.out.c_str());
    EXPECT_EQ(r.exit_code, 0) << f << ":\n" << r.err;
    EXPECT_NE(r.out.find("scene is valid"), std::string::npos) << f;
    EXPECT_NE(r.out.find("estimated dt"), std::string::npos) << f;
    EXPECT_TRUE(r.err.empty()) << f << ": " << r.err;
  }
}

}  // namespace
}  // namespace floatsph::integration
