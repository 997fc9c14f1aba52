#include "report/text_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wiper::report {

std::string TextTable::to_string() const {
  std::vector<size_t> widths(header_.size(), 0);
  auto measure = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size() && i < widths.size(); ++i)
      widths[i] = std::max(widths[i], cells[i].size());
  };
  measure(header_);
  for (const auto& row : rows_) measure(row);
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (size_t i = 0; i < widths.size(); ++i) {
      const std::string cell = i < cells.size() ? cells[i] : "";
      text += (i ? "  " : "") + cell + std::string(widths[i] - cell.size(), ' ');
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text + "\n";
  };
  std::string text = line(header_);
  size_t total = 0;
  for (size_t w : widths) total += w;
  text += std::string(total + 2 * (widths.size() - 1), '-') + "\n";
  for (const auto& row : rows_) text += line(row);
  return text;
}

std::string fixed_digits(double value, int digits) {
  if (std::isnan(value)) return "-";
  if (value == 0.0) value = 0.0;  // no "-0" in tables
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

}  // namespace wiper::report
