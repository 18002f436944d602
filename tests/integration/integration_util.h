// Helpers shared by the integration tests: temporary folders, running the
// floatsph binary with its output captured, and reading CSV files.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace floatsph::integration {

namespace fs = std::filesystem;

inline fs::path source_dir() {
  return fs::path(FLOATSPH_SOURCE_DIR);
}
// The published reference data carried in the repository (tests/reference).
inline fs::path reference_dir() {
  return fs::path(FLOATSPH_REFERENCE_DIR);
}
inline fs::path scene_file(const std::string& name) {
  return source_dir() / "configs" / name;
}

// A fresh, empty folder for one test, removed when it goes out of scope.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name =
        "floatsph_integ_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    if (info) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Single-quoted for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string q(1, '\'');
  for (char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs `floatsph ARGS...` with stdout and stderr captured into `capture_dir`
// (which must exist and not be the output folder under test); `env` is
// prepended as environment assignments ("NAME=value ...").
inline CommandResult run_floatsph(const std::vector<std::string>& args, const fs::path& capture_dir,
                                  const std::string& env = "") {
  std::string cmd;
  if (!env.empty()) cmd.append("env ").append(env).push_back(' ');
  cmd.append(shell_quote(FLOATSPH_BINARY));
  for (const auto& a : args) cmd.append(1, ' ').append(shell_quote(a));
  const fs::path out = capture_dir / "captured_stdout.txt";
  const fs::path err = capture_dir / "captured_stderr.txt";
  cmd.append(" > ").append(shell_quote(out.string()));
  cmd.append(" 2> ").append(shell_quote(err.string()));
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// A CSV file with a header row (lines starting with '#' are skipped);
// `widths` holds every data row's column count.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<std::size_t> widths;
  bool parsed_all = true;  // every cell read as a number

  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

inline std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

inline Csv read_csv(const fs::path& p) {
  Csv csv;
  std::istringstream in(read_text(p));
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;  // comment lines
    if (first) {
      csv.header = split(line);
      first = false;
      continue;
    }
    const auto cells = split(line);
    csv.widths.push_back(cells.size());
    std::vector<double> row;
    for (const auto& c : cells) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0') csv.parsed_all = false;
      row.push_back(v);
    }
    csv.rows.push_back(row);
  }
  return csv;
}

// Linear interpolation of column `col` at time t (column 0 is time).
inline double interpolate(const Csv& csv, int col, double t) {
  const auto& r = csv.rows;
  if (r.empty()) return 0.0;
  if (t <= r.front()[0]) return r.front()[col];
  for (std::size_t i = 1; i < r.size(); ++i) {
    if (r[i][0] >= t) {
      const double t0 = r[i - 1][0], t1 = r[i][0];
      const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
      return (1.0 - w) * r[i - 1][col] + w * r[i][col];
    }
  }
  return r.back()[col];
}

}  // namespace floatsph::integration
