#include "html_report/tables.h"

#include <cmath>

#include "core/units.h"
#include "html_report/html.h"

namespace wiper::html_report {

std::string number_cell(double value, const std::string& key, int digits) {
  std::string attributes = "class=\"num\"";
  if (!key.empty())
    attributes += " data-key=\"" + escape(key) + "\" data-value=\"" + exact_number(value) + "\"";
  return element("td", display_number(value, digits), attributes);
}

std::string text_cell(const std::string& text) { return element("td", escape(text)); }

std::string figure_table(const std::vector<FigureRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const FigureRow& r : rows) {
    double difference = r.simulated - r.predicted;
    if (r.is_angle) difference -= 2 * kPi * std::ceil((difference - kPi) / (2 * kPi));
    const double relative = r.predicted != 0 && !r.is_angle ? difference / std::abs(r.predicted) : NAN;
    cells.push_back({text_cell(r.label), number_cell(r.simulated, r.simulated_key),
                     number_cell(r.spread, r.spread_key, 3), number_cell(r.predicted, r.predicted_key),
                     number_cell(difference, {}, 3),
                     element("td", std::isnan(relative) ? "n/a" : display_number(100 * relative, 3) + " %",
                             "class=\"num\"")});
  }
  return table({"figure", "simulated", "spread (std)", "predicted", "difference", "relative"}, cells, "figures");
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::string& css_class) {
  std::string html = css_class.empty() ? "<table>" : "<table class=\"" + escape(css_class) + "\">";
  html += "<thead><tr>";
  for (const std::string& h : header) html += element("th", escape(h));
  html += "</tr></thead><tbody>\n";
  for (const auto& row : rows) {
    html += "<tr>";
    for (const std::string& cell : row) html += cell;
    html += "</tr>\n";
  }
  return html + "</tbody></table>";
}

}  // namespace wiper::html_report
