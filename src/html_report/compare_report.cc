#include "html_report/compare_report.h"

#include <algorithm>
#include <cmath>

#include "html_report/directory_files.h"
#include "html_report/html.h"
#include "html_report/json_file.h"
#include "html_report/tables.h"

namespace wiper::html_report {

namespace fs = std::filesystem;

namespace {

const char* const kModels[] = {"exact_planar", "map"};

std::string outcome_html(const JsonFile& compare) {
  const std::string outcome = compare.text("outcome");
  std::string html = "<p class=\"outcome\"><span class=\"verdict verdict-" + escape(outcome) +
                     "\" data-key=\"outcome\">" + escape(outcome) + "</span>";
  const std::string reason = compare.text("reason");
  if (!reason.empty()) html += " <span class=\"reason\" data-key=\"reason\">" + escape(reason) + "</span>";
  html += " physics mode <span data-key=\"physics_mode\">" + escape(compare.text("physics_mode")) + "</span></p>\n";
  return html + table({"", "value"},
                      {{text_cell("physics impacts"), number_cell(compare.number("impacts"), "impacts", 10)},
                       {text_cell("end time [s]"), number_cell(compare.number("end_time_s"), "end_time_s")}},
                      "outcome-table");
}

// Rows: each statistic; columns: each model over each window present.
std::string one_step_html(const JsonFile& compare) {
  std::vector<std::string> windows = {"one_step"};
  if (compare.contains("one_step_steady")) windows.push_back("one_step_steady");
  std::vector<std::string> header = {"error (prediction - physics)"};
  for (const std::string& w : windows)
    for (const char* model : kModels)
      header.push_back(std::string(model == std::string("map") ? "map B~" : "exact planar") +
                       (w == "one_step" ? ", all impacts" : ", steady window"));
  const std::pair<const char*, const char*> counts[] = {{"predicted", "impacts predicted"},
                                                        {"failed", "predictions failed"}};
  const std::pair<const char*, const char*> figures[] = {{"time_s", "impact time [s]"},
                                                         {"position_m", "centre position [m]"},
                                                         {"velocity_before_mps", "velocity before [m/s]"},
                                                         {"velocity_after_mps", "velocity after [m/s]"}};
  const std::pair<const char*, const char*> statistics[] = {
      {"max_abs", "max |error|"}, {"rms", "rms"}, {"mean", "mean"}, {"max_relative", "max relative"}};
  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, label] : counts) {
    std::vector<std::string> row = {text_cell(label)};
    for (const std::string& w : windows)
      for (const char* model : kModels) {
        const std::string path = w + "." + model + "." + key;
        row.push_back(number_cell(compare.number(path), path, 10));
      }
    rows.push_back(row);
  }
  for (const auto& [figure, figure_label] : figures)
    for (const auto& [statistic, statistic_label] : statistics) {
      std::vector<std::string> row = {text_cell(std::string(figure_label) + ", " + statistic_label)};
      for (const std::string& w : windows)
        for (const char* model : kModels) {
          const std::string path = w + "." + model + "." + figure + "." + statistic;
          row.push_back(number_cell(compare.number_or_nan(path), path, 4));
        }
      rows.push_back(row);
    }
  return "<p>From the physics state just after impact k, the next impact as each model predicts it "
         "(docs/compare.md). Relative errors: time over the flight, position over the centre's distance "
         "from the pivots' midpoint, velocities over the speed before the impact.</p>\n" +
         table(header, rows, "errors");
}

std::string steady_state_html(const JsonFile& compare) {
  const std::string s = "steady_state.", p = "steady_state.predicted.";
  std::vector<FigureRow> rows;
  const auto add = [&](const std::string& label, const std::string& mean, const std::string& spread,
                       const std::string& predicted, bool is_angle = false) {
    FigureRow row{label,
                  compare.number_or_nan(s + mean),
                  s + mean,
                  spread.empty() ? NAN : compare.number_or_nan(s + spread),
                  spread.empty() ? std::string() : s + spread,
                  compare.number_or_nan(p + predicted),
                  p + predicted,
                  is_angle};
    if (!std::isnan(row.simulated) || !std::isnan(row.predicted)) rows.push_back(row);
  };
  add("flight [s]", "flight_mean_s", "flight_std_s", "flight_s");
  for (const char* edge : {"right", "left"}) {
    const std::string e = std::string(edge) + ".", name = std::string(edge) + " arm";
    add("contact from the pivot, " + name + " [m]", e + "contact_mean_m", e + "contact_std_m", "contact_m");
    add("impact phase, " + name + " [rad]", e + "phase_mean_rad", e + "phase_std_rad",
        std::string("phase_") + edge + "_rad", true);
    add("Vr after the impact, " + name + " [m/s]", e + "Vr_mean_mps", "", "Vr_mps");
    add("Vn after the impact, " + name + " [m/s]", e + "Vn_mean_mps", "", "Vn_mps");
    add("R, " + name + " [m]", e + "R_mean_m", "", "R_m");
  }
  return "<p>The physics over the steady window against the orbit's fixed point (6.44), (6.48)-(6.51), "
         "(6.58). The left arm's predicted phase is phi_r + (2m - 1) pi as compare.json holds it; phase "
         "differences are taken modulo 2 pi.</p>\n" +
         figure_table(rows);
}

std::string eigenvalue_text(const nlohmann::json& z) {
  if (!z.is_object() || !z.contains("re") || !z.contains("im") || !z["re"].is_number() || !z["im"].is_number())
    return "?";
  const double re = z["re"].get<double>(), im = z["im"].get<double>();
  std::string text = display_number(re, 5);
  if (im != 0) text += (im > 0 ? " + " : " - ") + display_number(std::abs(im), 5) + "i";
  return text;
}

std::string eigenvalues_html(const JsonFile& compare) {
  if (!compare.contains("return_map"))
    return "<p>No return map in compare.json (run without <code>--no-jacobian</code>; see the notes).</p>";
  const char* const models[] = {"physics", "exact_planar", "map"};
  std::vector<std::vector<std::string>> rows;
  size_t count = 0;
  for (const char* model : models) {
    const std::string base = std::string("return_map.") + model;
    if (compare.contains(base + ".eigenvalues")) count = std::max(count, compare.at(base + ".eigenvalues").size());
  }
  for (size_t i = 0; i < count; ++i) {
    std::vector<std::string> row = {text_cell("eigenvalue " + std::to_string(i + 1))};
    for (const char* model : models) {
      const std::string path = std::string("return_map.") + model + ".eigenvalues." + std::to_string(i);
      row.push_back(compare.contains(path) ? element("td", escape(eigenvalue_text(compare.at(path))), "class=\"num\"")
                                           : text_cell("-"));
    }
    rows.push_back(row);
  }
  std::vector<std::string> radius = {text_cell("spectral radius")}, verdict = {text_cell("verdict")},
                           residual = {text_cell("fixed-point residual")};
  for (const char* model : models) {
    const std::string base = std::string("return_map.") + model;
    const bool ok = compare.contains(base + ".spectral_radius");
    radius.push_back(ok ? number_cell(compare.number(base + ".spectral_radius"), base + ".spectral_radius")
                        : text_cell(compare.contains(base + ".reason") ? compare.text(base + ".reason") : "-"));
    verdict.push_back(compare.contains(base + ".verdict") ? text_cell(compare.text(base + ".verdict")) : text_cell("-"));
    residual.push_back(compare.contains(base + ".fixed_point_residual")
                           ? number_cell(compare.number_or_nan(base + ".fixed_point_residual"),
                                         base + ".fixed_point_residual", 3)
                           : text_cell("-"));
  }
  rows.push_back(radius);
  rows.push_back(verdict);
  rows.push_back(residual);
  return "<p>The one-step return map's Jacobian in the coordinates (6.63): fitted by least squares to shots "
         "of the physics plant and of the exact planar model, and the map B~'s analytic one "
         "(docs/compare.md). Inside the unit circle is stable.</p>\n" +
         table({"", "physics (least squares)", "exact planar (least squares)", "map B~ (analytic)"}, rows,
               "eigenvalues");
}

std::string notes_html(const JsonFile& compare) {
  if (!compare.contains("notes") || !compare.at("notes").is_array() || compare.at("notes").empty()) return {};
  std::string html = "<ul class=\"notes\">";
  for (const nlohmann::json& note : compare.at("notes"))
    html += element("li", escape(note.is_string() ? note.get<std::string>() : note.dump()));
  return html + "</ul>";
}

}  // namespace

Page compare_page(const fs::path& dir, const std::string& display_dir) {
  const JsonFile compare(dir / "compare.json", (fs::path(display_dir) / "compare.json").string());
  Page page;
  page.kind = "compare";
  page.title = "wiper compare: " + compare.text("scenario");
  page.summary = outcome_html(compare);
  page.sections.push_back({"one-step", "One-step errors: exact planar model and map B~", one_step_html(compare)});
  if (compare.contains("steady_state"))
    page.sections.push_back({"steady-state", "Steady state against the fixed point", steady_state_html(compare)});
  page.sections.push_back({"eigenvalues", "Eigenvalues of the return map", eigenvalues_html(compare)});
  const std::string notes = notes_html(compare);
  if (!notes.empty()) page.sections.push_back({"notes", "Notes", notes});
  if (has_plots(dir)) page.sections.push_back({"plots", "Plots", plots_html(dir, display_dir)});
  if (fs::exists(dir / "scenario.yaml"))
    page.sections.push_back({"scenario", "Resolved scenario (scenario.yaml)",
                             text_file_html(dir / "scenario.yaml", (fs::path(display_dir) / "scenario.yaml").string())});
  page.sections.push_back({"files", "Files", file_list_html(dir)});
  return page;
}

}  // namespace wiper::html_report
