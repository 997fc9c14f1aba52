#pragma once
// Tables of figures. Every number the page takes from a JSON file is written
// in a cell that says where it came from (data-key: the dotted key path in
// that file, data-value: the exact number), so that a reader, or the
// Chromium test, can check the page against the file.

#include <string>
#include <vector>

namespace wiper::html_report {

// <td> of a number from a file: display_number(value) with data-key and data-value.
std::string number_cell(double value, const std::string& key = {}, int digits = 6);
std::string text_cell(const std::string& text);

// A simulated figure beside its analytic prediction.
struct FigureRow {
  std::string label;  // with the unit, e.g. "flight after the right arm [s]"
  double simulated = 0;
  std::string simulated_key;
  double spread = 0;  // standard deviation over the window (NaN: none)
  std::string spread_key;
  double predicted = 0;  // NaN: no prediction
  std::string predicted_key;
  // A phase [rad]: the difference is taken modulo 2 pi, into (-pi, pi], and
  // has no relative size.
  bool is_angle = false;
};

// Columns: figure, simulated, spread, predicted, difference (simulated -
// predicted), relative difference (over |predicted|).
std::string figure_table(const std::vector<FigureRow>& rows);

// A table with a header row; cells are given as HTML (<td>...</td> each).
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::string& css_class = {});

}  // namespace wiper::html_report
