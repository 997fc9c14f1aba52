#pragma once
// A CSV table built row by row; numbers are written in their shortest
// round-trip form, so the same values always give the same bytes.

#include <string>
#include <vector>

namespace wiper::report {

class CsvTable {
 public:
  // `missing` is the text of a NaN cell (empty by default).
  explicit CsvTable(std::vector<std::string> header, std::string missing = "");
  // Cells are numbers or text; a NaN is written as the table's missing text.
  class Row {
   public:
    Row& add(double value);
    Row& add(const std::string& text);
    Row& add(const char* text) { return add(std::string(text)); }
    Row& add(int value);

   private:
    friend class CsvTable;
    explicit Row(std::string missing) : missing_(std::move(missing)) {}
    std::string missing_;
    std::vector<std::string> cells_;
  };
  Row& add_row();
  std::string to_string() const;
  size_t size() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::string missing_;
  std::vector<Row> rows_;
};

}  // namespace wiper::report
