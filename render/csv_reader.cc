#include "render/csv_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "render/recording_error.h"

namespace wiper::render {

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return cells;
    }
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) text.append(i ? "," : "").append(names[i]);
  return text;
}

// Quotes a cell for a message, cut short so that a fuzzed megabyte cell stays readable.
std::string quoted(std::string_view cell) {
  std::string text = "\"";
  text.append(cell.substr(0, 40));
  if (cell.size() > 40) text.append("...");
  return text.append("\"");
}

}  // namespace

CsvReader::CsvReader(const std::filesystem::path& path, std::string display, std::vector<std::string> columns)
    : display_(std::move(display)), columns_(std::move(columns)) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordingError(display_, 0, "cannot be read", "a file of the run directory (docs/recording.md)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  content_ = buffer.str();
  std::string_view first;
  if (!read_line(first)) fail("the file is empty", std::string("a header naming ").append(joined(columns_)));
  find_columns(first);
}

void CsvReader::find_columns(std::string_view header) {
  const std::vector<std::string_view> names = split(header);
  header_cells_ = names.size();
  const std::string expected = std::string("a header naming ").append(joined(columns_)).append(" (in any order, among others)");
  const std::string is = std::string("the header is ").append(quoted(header));
  for (const std::string& column : columns_) {
    const auto found = std::find(names.begin(), names.end(), column);
    if (found == names.end()) fail(std::string(is).append(", without ").append(column), expected);
    if (std::find(found + 1, names.end(), column) != names.end())
      fail(std::string(is).append(", with ").append(column).append(" twice"), expected);
    positions_.push_back(static_cast<size_t>(found - names.begin()));
  }
}

std::string_view CsvReader::cell(std::string_view column) const {
  const auto found = std::find(columns_.begin(), columns_.end(), column);
  if (found == columns_.end())
    throw std::logic_error(std::string("CsvReader: column ").append(column).append(" was not asked for at construction"));
  return cells_.at(positions_[static_cast<size_t>(found - columns_.begin())]);
}

bool CsvReader::read_line(std::string_view& line) {
  if (cursor_ >= content_.size()) return false;
  const size_t end = content_.find('\n', cursor_);
  const size_t stop = end == std::string::npos ? content_.size() : end;
  line = std::string_view(content_).substr(cursor_, stop - cursor_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  cursor_ = stop + 1;
  ++line_;
  return true;
}

bool CsvReader::next_row() {
  std::string_view line;
  if (!read_line(line)) return false;
  if (line.empty()) {
    // Only a final newline may leave an empty line.
    if (cursor_ >= content_.size()) return false;
    fail("an empty line", "one row per line, no blank lines");
  }
  if (line.find('\0') != std::string_view::npos) fail("a NUL byte", "text");
  cells_ = split(line);
  if (cells_.size() != header_cells_)
    fail(std::to_string(cells_.size()).append(" cells"),
         std::to_string(header_cells_).append(" cells, as many as the header has"));
  return true;
}

double CsvReader::number(std::string_view column, bool allow_nan) const {
  const std::string_view text = cell(column);
  const std::string what = std::string("column ").append(column).append(": ").append(quoted(text));
  const std::string expected = allow_nan ? "a finite number in C locale, or nan" : "a finite number in C locale";
  if (text.empty() || text == "nan") {
    if (allow_nan) return NAN;
    fail(what + " is not a number", expected);
  }
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    fail(what + " is not a number", expected);
  if (!std::isfinite(value)) fail(what + " is not finite", expected);
  return value;
}

int CsvReader::integer(std::string_view column, int lo, int hi) const {
  const std::string_view text = cell(column);
  const std::string expected = "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < lo || value > hi)
    fail(std::string("column ").append(column).append(": ").append(quoted(text)), expected);
  return value;
}

std::string_view CsvReader::text(std::string_view column) const { return cell(column); }

void CsvReader::fail(const std::string& problem, const std::string& expected) const {
  throw RecordingError(display_, line_, problem, expected);
}

}  // namespace wiper::render
