#include "sph/io/csv_series.h"

#include <stdexcept>

#include "sph/io/atomic_file.h"
#include "sph/io/number_format.h"

namespace floatsph {
namespace {

void append_text(std::string& out, std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += s;
    return;
  }
  out += '"';
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void append_cell(std::string& out, double v) {
  append_double(out, v);
}

void append_cell(std::string& out, const CsvCell& cell) {
  if (const double* v = std::get_if<double>(&cell.value)) {
    append_double(out, *v);
  } else {
    append_text(out, std::get<std::string>(cell.value));
  }
}

}  // namespace

CsvSeries::CsvSeries(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvSeries: a table needs at least one column");
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) text_ += ',';
    append_text(text_, columns_[i]);
  }
  text_ += '\n';
  header_size_ = text_.size();
}

template <class Range>
void CsvSeries::append_row(const Range& cells) {
  if (cells.size() != columns_.size()) {
    throw std::invalid_argument("CsvSeries: row has " + std::to_string(cells.size()) +
                                " cells, the header has " + std::to_string(columns_.size()) +
                                " columns");
  }
  bool first = true;
  for (const auto& cell : cells) {
    if (!first) text_ += ',';
    first = false;
    append_cell(text_, cell);
  }
  text_ += '\n';
  ++rows_;
}

void CsvSeries::add_row(const std::vector<double>& values) {
  append_row(values);
}
void CsvSeries::add_row(const std::vector<CsvCell>& cells) {
  append_row(cells);
}
void CsvSeries::add_row(std::initializer_list<CsvCell> cells) {
  append_row(cells);
}

void CsvSeries::clear() {
  text_.resize(header_size_);
  rows_ = 0;
}

void CsvSeries::restore(std::string text, std::size_t rows) {
  if (text.compare(0, header_size_, text_, 0, header_size_) != 0)
    throw std::invalid_argument("CsvSeries: the saved table has another header");
  text_ = std::move(text);
  rows_ = rows;
}

void CsvSeries::flush(const std::filesystem::path& path) const {
  write_file_atomically(path, text_);
}

}  // namespace floatsph
