#include "sph/io/atomic_file.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/io/temp_dir.h"

namespace floatsph {
namespace {

using test::TempDir;

TEST(AtomicFile, CreatesAndReplacesContent) {
  TempDir dir;
  const auto file = dir / "out.txt";
  write_file_atomically(file, "first version, rather long\n");
  EXPECT_EQ(test::read_file(file), "first version, rather long\n");
  write_file_atomically(file, "second\n");
  EXPECT_EQ(test::read_file(file), "second\n");
  EXPECT_EQ(test::count_entries(dir.path()), 1u);  // no temporary file left behind
}

TEST(AtomicFile, WritesEmptyAndBinaryContent) {
  TempDir dir;
  const auto file = dir / "blob.bin";
  write_file_atomically(file, "");
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_EQ(std::filesystem::file_size(file), 0u);
  const std::string binary("a\0b\xff\n", 5);
  write_file_atomically(file, binary);
  EXPECT_EQ(test::read_file(file), binary);
  EXPECT_EQ(test::count_entries(dir.path()), 1u);
}

TEST(AtomicFile, LargeContent) {
  TempDir dir;
  const auto file = dir / "large.dat";
  std::string big(20 * 1024 * 1024 + 7, 'x');
  big.back() = 'y';
  write_file_atomically(file, big);
  EXPECT_EQ(test::read_file(file), big);
  EXPECT_EQ(test::count_entries(dir.path()), 1u);
}

TEST(AtomicFile, MissingDirectoryThrowsWithPath) {
  TempDir dir;
  const auto file = dir / "no_such_folder" / "out.csv";
  try {
    write_file_atomically(file, "data");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  }
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_EQ(test::count_entries(dir.path()), 0u);
}

TEST(AtomicFile, TargetIsADirectoryThrowsAndCleansUp) {
  TempDir dir;
  const auto target = dir / "taken";
  std::filesystem::create_directories(target / "inside");
  EXPECT_THROW(write_file_atomically(target, "data"), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_directory(target));
  EXPECT_EQ(test::count_entries(dir.path()), 1u);  // the temporary file was removed
}

TEST(AtomicFile, RelativePathInCurrentFolder) {
  TempDir dir;
  const auto old = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  write_file_atomically("plain.txt", "here");
  std::filesystem::current_path(old);
  EXPECT_EQ(test::read_file(dir / "plain.txt"), "here");
  EXPECT_EQ(test::count_entries(dir.path()), 1u);
}

}  // namespace
}  // namespace floatsph
