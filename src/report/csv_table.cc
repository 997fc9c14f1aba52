#include "report/csv_table.h"

#include <cmath>
#include <stdexcept>

#include "core/parameter_error.h"

namespace wiper::report {

CsvTable::CsvTable(std::vector<std::string> header, std::string missing)
    : header_(std::move(header)), missing_(std::move(missing)) {}

CsvTable::Row& CsvTable::Row::add(double value) {
  cells_.push_back(std::isnan(value) ? missing_ : format_number(value));
  return *this;
}

CsvTable::Row& CsvTable::Row::add(const std::string& text) {
  if (text.find_first_of(",\"\n") != std::string::npos) {
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    cells_.push_back(quoted + "\"");
  } else {
    cells_.push_back(text);
  }
  return *this;
}

CsvTable::Row& CsvTable::Row::add(int value) {
  cells_.push_back(std::to_string(value));
  return *this;
}

CsvTable::Row& CsvTable::add_row() { return rows_.emplace_back(Row(missing_)); }

std::string CsvTable::to_string() const {
  auto join = [](const std::vector<std::string>& cells) {
    std::string line;
    for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
    return line + "\n";
  };
  std::string text = join(header_);
  for (const Row& row : rows_) {
    if (row.cells_.size() != header_.size())
      throw std::logic_error("CSV row has " + std::to_string(row.cells_.size()) +
                             " cells for a header of " + std::to_string(header_.size()));
    text += join(row.cells_);
  }
  return text;
}

}  // namespace wiper::report
