#pragma once
// The tests read the run directory's CSV files (docs/recording.md) as every
// reader should: each column by the name its header gives it, never by place.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace wiper::test {

class CsvColumns {
 public:
  explicit CsvColumns(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    if (std::getline(in, line)) header_ = split(line);
    while (std::getline(in, line)) rows_.push_back(split(line));
  }
  const std::vector<std::string>& header() const { return header_; }
  size_t size() const { return rows_.size(); }
  bool has(const std::string& name) const { return find(name) < header_.size(); }
  // Throws std::out_of_range for a column the header lacks or a short row.
  const std::string& text(size_t row, const std::string& name) const {
    const size_t column = find(name);
    if (column == header_.size()) throw std::out_of_range("no column " + name);
    return rows_.at(row).at(column);
  }
  // NaN for "nan", as written for a value that does not exist.
  double number(size_t row, const std::string& name) const { return std::stod(text(row, name)); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;

  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  }
  size_t find(const std::string& name) const {
    size_t i = 0;
    while (i < header_.size() && header_[i] != name) ++i;
    return i;
  }
};

}  // namespace wiper::test
