#pragma once
// A whole CSV file read strictly, for the report: a header, then rows of as
// many cells as the header. Columns are found by name (files may gain
// columns, docs/recording.md); numbers are C-locale (std::from_chars), "nan"
// or an empty cell where a value may be missing. Anything else is a
// ReportInputError naming the file, the line and the column.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wiper::html_report {

class CsvFile {
 public:
  // Reads `path`; `display` names it in errors.
  CsvFile(const std::filesystem::path& path, std::string display);

  const std::vector<std::string>& header() const { return header_; }
  size_t rows() const { return cells_.size(); }
  bool has_column(std::string_view name) const;
  // The line of row i in the file (the header is line 1).
  int line_of(size_t row) const { return static_cast<int>(row) + 2; }

  std::string_view text(size_t row, std::string_view column) const;
  // A number; NaN for "nan" or an empty cell when allow_missing, an error otherwise.
  double number(size_t row, std::string_view column, bool allow_missing = true) const;
  // A whole number.
  long integer(size_t row, std::string_view column) const;

  // Throws ReportInputError at row `row` (or the header for row = npos).
  [[noreturn]] void fail(size_t row, const std::string& problem, const std::string& expected = {}) const;

 private:
  std::string display_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  size_t column_index(std::string_view name) const;
};

// Parses a C-locale number in full, "nan" as NaN; false when `text` is not one.
bool parse_number(std::string_view text, double& value);

}  // namespace wiper::html_report
