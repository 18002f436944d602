#include "sph/io/csv_series.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sph/io/number_format.h"
#include "tests/io/temp_dir.h"

namespace floatsph {
namespace {

using test::TempDir;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

TEST(NumberFormat, RoundTripsExactly) {
  const double values[] = {0.1,
                           1e-300,
                           123456.789012345,
                           -2.5,
                           0.0,
                           1.0 / 3.0,
                           6.02214076e23,
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::nextafter(1.0, 2.0)};
  for (double v : values) {
    const std::string s = format_double(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(3.0), "3");
  EXPECT_EQ(format_double(std::nan("")), "nan");
  EXPECT_EQ(format_double(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(CsvSeries, HeaderAndNumericRows) {
  TempDir dir;
  CsvSeries csv({"t", "a", "b"});
  csv.add_row(std::vector<double>{0.1, 1e-300, 123456.789012345});
  csv.add_row({2.0, -0.5, 7.0});
  EXPECT_EQ(csv.row_count(), 2u);
  const auto file = dir / "probes.csv";
  csv.flush(file);

  const auto lines = split_lines(test::read_file(file));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t,a,b");
  const auto f = split_fields(lines[1]);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(std::strtod(f[0].c_str(), nullptr), 0.1);
  EXPECT_EQ(std::strtod(f[1].c_str(), nullptr), 1e-300);
  EXPECT_EQ(std::strtod(f[2].c_str(), nullptr), 123456.789012345);
  EXPECT_EQ(lines[2], "2,-0.5,7");
  EXPECT_EQ(test::count_entries(dir.path()), 1u);
}

TEST(CsvSeries, StringCells) {
  CsvSeries csv({"t", "line", "body", "tension"});
  csv.add_row({0.25, "line_1", std::string("buoy"), 1500.5});
  csv.add_row({0.5, std::string_view("a,b"), "say \"hi\"", 3});
  const auto lines = split_lines(std::string(csv.text()));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t,line,body,tension");
  EXPECT_EQ(lines[1], "0.25,line_1,buoy,1500.5");
  EXPECT_EQ(lines[2], "0.5,\"a,b\",\"say \"\"hi\"\"\",3");
}

TEST(CsvSeries, CellVectorAndIntegers) {
  CsvSeries csv({"t", "body", "n"});
  std::vector<CsvCell> row;
  row.emplace_back(1.5);
  row.emplace_back("box");
  row.emplace_back(42);
  csv.add_row(row);
  const int body_index = 7;
  csv.add_row({2.5, "cyl", body_index});
  EXPECT_EQ(csv.text(), "t,body,n\n1.5,box,42\n2.5,cyl,7\n");
}

TEST(CsvSeries, WrongWidthThrows) {
  CsvSeries csv({"t", "x"});
  EXPECT_THROW(csv.add_row(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(csv.add_row({1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_EQ(csv.row_count(), 0u);
  EXPECT_EQ(csv.text(), "t,x\n");
}

TEST(CsvSeries, RepeatedFlushKeepsWholeFile) {
  TempDir dir;
  const auto file = dir / "bodies.csv";
  CsvSeries csv({"t", "x"});
  csv.flush(file);
  EXPECT_EQ(test::read_file(file), "t,x\n");
  for (int i = 0; i < 5; ++i) {
    csv.add_row({0.1 * i, static_cast<double>(i)});
    csv.flush(file);
    EXPECT_EQ(split_lines(test::read_file(file)).size(), static_cast<std::size_t>(i + 2));
  }
  csv.clear();
  csv.flush(file);
  EXPECT_EQ(test::read_file(file), "t,x\n");
  EXPECT_EQ(test::count_entries(dir.path()), 1u);
}

TEST(CsvSeries, ManyRowsStayFast) {
  TempDir dir;
  const auto file = dir / "big.csv";
  std::vector<std::string> header = {"t", "body"};
  for (int c = 0; c < 19; ++c) header.push_back(std::string(1, 'c').append(std::to_string(c)));
  CsvSeries csv(header);
  const auto start = std::chrono::steady_clock::now();
  std::vector<CsvCell> row(header.size(), CsvCell(0.0));
  for (int i = 0; i < 100000; ++i) {
    row[0] = CsvCell(i * 1e-3);
    row[1] = CsvCell("body");
    for (int c = 0; c < 19; ++c) row[2 + c] = CsvCell(std::sin(i + c));
    csv.add_row(row);
    if (i % 20000 == 0) csv.flush(file);
  }
  csv.flush(file);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(csv.row_count(), 100000u);
  EXPECT_EQ(std::filesystem::file_size(file), csv.text().size());
  EXPECT_LT(seconds, 10.0);
  const auto lines = split_lines(test::read_file(file));
  ASSERT_EQ(lines.size(), 100001u);
  const auto last = split_fields(lines.back());
  EXPECT_EQ(std::strtod(last[0].c_str(), nullptr), 99999 * 1e-3);
  EXPECT_EQ(std::strtod(last[20].c_str(), nullptr), std::sin(99999 + 18));
}

}  // namespace
}  // namespace floatsph
