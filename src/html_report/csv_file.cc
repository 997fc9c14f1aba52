#include "html_report/csv_file.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "html_report/input_error.h"

namespace wiper::html_report {

namespace {

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> cells;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    cells.emplace_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

}  // namespace

bool parse_number(std::string_view text, double& value) {
  if (text == "nan" || text == "-nan") {
    value = NAN;
    return true;
  }
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && ptr == end;
}

CsvFile::CsvFile(const std::filesystem::path& path, std::string display) : display_(std::move(display)) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ReportInputError(display_, 0, "cannot be read", "a CSV file");
  std::string line;
  int number = 0;
  while (std::getline(file, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      header_ = split(line);
      if (line.empty()) throw ReportInputError(display_, 1, "empty header", "a header of column names");
      continue;
    }
    if (line.empty()) {
      // Only a file's end may hold empty lines.
      std::string rest;
      while (std::getline(file, rest))
        if (!rest.empty()) throw ReportInputError(display_, number, "empty line inside the table");
      break;
    }
    std::vector<std::string> cells = split(line);
    if (cells.size() != header_.size())
      throw ReportInputError(display_, number, std::to_string(cells.size()) + " cells",
                             std::to_string(header_.size()) + " as in the header");
    cells_.push_back(std::move(cells));
  }
  if (number == 0) throw ReportInputError(display_, 0, "empty file", "a header of column names");
}

bool CsvFile::has_column(std::string_view name) const {
  for (const std::string& h : header_)
    if (h == name) return true;
  return false;
}

size_t CsvFile::column_index(std::string_view name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw ReportInputError(display_, 1, "no column " + std::string(name), "a header naming it");
}

void CsvFile::fail(size_t row, const std::string& problem, const std::string& expected) const {
  throw ReportInputError(display_, row == std::string::npos ? 1 : line_of(row), problem, expected);
}

std::string_view CsvFile::text(size_t row, std::string_view column) const { return cells_.at(row)[column_index(column)]; }

double CsvFile::number(size_t row, std::string_view column, bool allow_missing) const {
  const std::string_view cell = text(row, column);
  double value = 0;
  if (cell.empty() && allow_missing) return NAN;
  if (!parse_number(cell, value) || (!allow_missing && std::isnan(value)) || std::isinf(value))
    fail(row, "column " + std::string(column) + ": \"" + std::string(cell) + "\" is not a number",
         allow_missing ? "a finite number in C locale or nan" : "a finite number in C locale");
  return value;
}

long CsvFile::integer(size_t row, std::string_view column) const {
  const std::string_view cell = text(row, column);
  long value = 0;
  const char* end = cell.data() + cell.size();
  const auto [ptr, error] = std::from_chars(cell.data(), end, value);
  if (cell.empty() || error != std::errc() || ptr != end)
    fail(row, "column " + std::string(column) + ": \"" + std::string(cell) + "\" is not a whole number");
  return value;
}

}  // namespace wiper::html_report
