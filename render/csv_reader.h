#pragma once
// A strict reader of the recording's CSV files: the header must name every
// column the reader asks for, once, in any order (other columns are passed
// over, so files may gain columns); every row has as many cells as the header,
// numbers are in C locale (std::from_chars), and anything else is a
// RecordingError naming the file, the line, the column and what was expected.
// It is meant to survive fuzzing: no input makes it crash or read out of bounds.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wiper::render {

class CsvReader {
 public:
  // Reads `path` whole and finds each of `columns` in its header; `display`
  // names it in errors.
  CsvReader(const std::filesystem::path& path, std::string display, std::vector<std::string> columns);
  // Moves to the next row; false at the end of the file.
  bool next_row();
  int line() const { return line_; }

  // The cells of the current row, by column name: one of the constructor's
  // `columns` (another name is a programming error: std::logic_error).
  // A finite number; with allow_nan, also "nan" or an empty cell (docs/recording.md
  // writes nan for a value that does not exist).
  double number(std::string_view column, bool allow_nan = false) const;
  // A whole number in [lo, hi].
  int integer(std::string_view column, int lo, int hi) const;
  std::string_view text(std::string_view column) const;
  // Throws RecordingError at the current line.
  [[noreturn]] void fail(const std::string& problem, const std::string& expected) const;

 private:
  std::string display_;
  std::vector<std::string> columns_;
  std::vector<size_t> positions_;  // columns_[i] is the file's cell positions_[i]
  size_t header_cells_ = 0;
  std::string content_;
  size_t cursor_ = 0;
  int line_ = 0;
  std::vector<std::string_view> cells_;

  bool read_line(std::string_view& line);
  void find_columns(std::string_view header);
  std::string_view cell(std::string_view column) const;
};

}  // namespace wiper::render
