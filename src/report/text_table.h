#pragma once
// Aligned plain-text tables for people reading a terminal.

#include <string>
#include <vector>

namespace wiper::report {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::string to_string() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// A number with `digits` significant digits, for tables (not for files).
std::string fixed_digits(double value, int digits = 6);

}  // namespace wiper::report
