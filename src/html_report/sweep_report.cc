#include "html_report/sweep_report.h"

#include "html_report/directory_files.h"
#include "html_report/html.h"
#include "html_report/json_file.h"
#include "html_report/sweep_map.h"
#include "html_report/tables.h"

namespace wiper::html_report {

namespace fs = std::filesystem;

namespace {

std::string counts_html(const JsonFile& sweep) {
  std::vector<std::vector<std::string>> rows = {
      {text_cell("cells"), number_cell(sweep.number("cells"), "cells", 10)},
      {text_cell("finished"), number_cell(sweep.number("finished"), "finished", 10)},
      {text_cell("missing"), number_cell(sweep.number("missing"), "missing", 10)}};
  if (sweep.contains("verdicts") && sweep.at("verdicts").is_object())
    for (const auto& [verdict, count] : sweep.at("verdicts").items()) {
      const std::string key = "verdicts." + verdict;
      rows.push_back({text_cell("verdict " + verdict), number_cell(sweep.number(key), key, 10)});
    }
  return table({"", "cells"}, rows, "outcome-table");
}

std::string agreement_html(const JsonFile& sweep) {
  const std::string a = "map.agreement.";
  std::vector<std::vector<std::string>> rows = {
      {text_cell("cells compared"), number_cell(sweep.number(a + "compared"), a + "compared", 10)},
      {text_cell("agree"), number_cell(sweep.number(a + "agree"), a + "agree", 10)},
      {text_cell("fraction"), number_cell(sweep.number(a + "fraction"), a + "fraction")}};
  if (sweep.contains(a + "disagreements_by_kind") && sweep.at(a + "disagreements_by_kind").is_object())
    for (const auto& [kind, count] : sweep.at(a + "disagreements_by_kind").items()) {
      const std::string key = a + "disagreements_by_kind." + kind;
      rows.push_back({text_cell("disagree: " + kind), number_cell(sweep.number(key), key, 10)});
    }
  std::string html = "<p>A cell agrees when its run settles on the analytic orbit exactly where the orbit's "
                     "spectral radius on B~ (6.60) is below 1 (docs/sweeps.md).</p>\n" +
                     table({"", "cells"}, rows, "agreement");
  if (sweep.contains(a + "disagreements") && sweep.at(a + "disagreements").is_array() &&
      !sweep.at(a + "disagreements").empty()) {
    std::vector<std::vector<std::string>> cells;
    size_t i = 0;
    for (const nlohmann::json& d : sweep.at(a + "disagreements")) {
      const std::string base = a + "disagreements." + std::to_string(i++);
      const long index = static_cast<long>(sweep.number(base + ".index"));
      cells.push_back({"<td><a href=\"cells/" + std::to_string(index) + ".json\">" + std::to_string(index) + "</a></td>",
                       number_cell(sweep.number(base + ".x"), base + ".x"),
                       number_cell(sweep.number(base + ".y"), base + ".y"),
                       text_cell(d.contains("analytic") && d["analytic"].is_string() ? d["analytic"].get<std::string>() : "?"),
                       number_cell(sweep.number_or_nan(base + ".spectral_radius"), base + ".spectral_radius", 4),
                       text_cell(d.contains("simulated") && d["simulated"].is_string() ? d["simulated"].get<std::string>() : "?")});
    }
    html += "<h3>Disagreements</h3>\n" +
            table({"cell", "x", "y", "analytic", "spectral radius", "simulated"}, cells, "disagreements");
  }
  return html;
}

}  // namespace

Page sweep_page(const fs::path& dir, const std::string& display_dir) {
  const JsonFile sweep(dir / "sweep.json", (fs::path(display_dir) / "sweep.json").string());
  Page page;
  page.kind = "sweep";
  page.title = "wiper sweep: " + sweep.text("sweep");
  page.summary = counts_html(sweep);
  if (sweep.contains("map")) {
    const std::string x = sweep.text("map.x"), y = sweep.text("map.y");
    if (sweep.contains("map.agreement"))
      page.sections.push_back({"agreement", "Agreement with the analytic region", agreement_html(sweep)});
    if (fs::exists(dir / "map.csv"))
      page.sections.push_back({"map", "Stability map (analytic: " + sweep.text("map.analytic") + ")",
                               "<p>Each cell of the sweep (rerun one with <code>wiper sweep SWEEP.yaml --cell N</code>, "
                               "which prints its scenario).</p>\n" +
                                   sweep_map_svg(dir, display_dir, x, y)});
  }
  if (has_plots(dir)) page.sections.push_back({"plots", "Plots", plots_html(dir, display_dir)});
  page.sections.push_back({"files", "Files", file_list_html(dir)});
  return page;
}

}  // namespace wiper::html_report
