// Time-series tables (bodies.csv, moorings.csv, probes.csv) kept in memory
// and rewritten whole, atomically, at each flush.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace floatsph {

// One cell of a CSV row: a number or a text (a body or line name).
struct CsvCell {
  std::variant<double, std::string> value;

  template <class T>
  requires std::is_arithmetic_v<T> CsvCell(T v) : value(static_cast<double>(v)) {}
  CsvCell(const char* s) : value(std::string(s)) {}
  CsvCell(std::string s) : value(std::move(s)) {}
  CsvCell(std::string_view s) : value(std::string(s)) {}
};

// A table with a fixed header. Each row is formatted once, when added
// (numbers in their shortest round-trip form, text quoted per RFC 4180 when
// needed), so a flush costs one file write and no re-formatting.
class CsvSeries {
 public:
  explicit CsvSeries(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t row_count() const { return rows_; }

  // Each add_row throws std::invalid_argument unless it has one cell per column.
  void add_row(const std::vector<double>& values);
  void add_row(const std::vector<CsvCell>& cells);
  void add_row(std::initializer_list<CsvCell> cells);

  // Drops all rows, keeps the header.
  void clear();

  // The whole file: header line and one line per row, each ending in '\n'.
  std::string_view text() const { return text_; }

  // Replaces the rows by those of a text() saved earlier (a checkpoint);
  // throws std::invalid_argument when its header is not this table's.
  void restore(std::string text, std::size_t rows);

  // Rewrites `path` with text() via write_file_atomically.
  void flush(const std::filesystem::path& path) const;

 private:
  template <class Range>
  void append_row(const Range& cells);

  std::vector<std::string> columns_;
  std::string text_;
  std::size_t header_size_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace floatsph
