#include "html_report/run_report.h"

#include <cmath>

#include "html_report/directory_files.h"
#include "html_report/html.h"
#include "html_report/json_file.h"
#include "html_report/recording_data.h"
#include "html_report/tables.h"

namespace wiper::html_report {

namespace fs = std::filesystem;

namespace {

const char* const kArmNames[] = {"right arm", "left arm"};

// summary.json's outcome block: what happened, in a few lines.
std::string outcome_html(const JsonFile& summary) {
  const std::string outcome = summary.text("outcome");
  std::string html = "<p class=\"outcome\"><span class=\"verdict verdict-" + escape(outcome) + "\" data-key=\"outcome\">" +
                     escape(outcome) + "</span>";
  const std::string reason = summary.text("reason");
  if (!reason.empty()) html += " <span class=\"reason\" data-key=\"reason\">" + escape(reason) + "</span>";
  html += "</p>\n";
  std::vector<std::vector<std::string>> rows = {
      {text_cell("true impacts"), number_cell(summary.number("true_impacts"), "true_impacts", 10)},
      {text_cell("measured impacts"), number_cell(summary.number("measured_impacts"), "measured_impacts", 10)},
      {text_cell("end time [s]"), number_cell(summary.number("end_time_s"), "end_time_s")},
      {text_cell("clamped commands"), number_cell(summary.number("clamped_commands"), "clamped_commands", 10)},
      {text_cell("steady-state window [impacts]"),
       number_cell(summary.number("steady_state.impacts"), "steady_state.impacts", 10)}};
  return html + table({"", "value"}, rows, "outcome-table");
}

// One figure, per arm or for both: a row when the run or the prediction has a value.
void add_figure(std::vector<FigureRow>& rows, const JsonFile& summary, const std::string& label,
                const std::string& mean, const std::string& spread, const std::string& predicted,
                bool is_angle = false) {
  const std::string s = "steady_state.";
  FigureRow row{label,
                summary.number_or_nan(s + mean),
                s + mean,
                spread.empty() ? NAN : summary.number_or_nan(s + spread),
                spread.empty() ? std::string() : s + spread,
                summary.number_or_nan(s + predicted),
                s + predicted,
                is_angle};
  if (!std::isnan(row.simulated) || !std::isnan(row.predicted)) rows.push_back(row);
}

std::string steady_state_html(const JsonFile& summary) {
  std::vector<FigureRow> rows;
  add_figure(rows, summary, "flight, both arms [s]", "flight_mean_s", "flight_std_s", "predicted_flight_s");
  for (int arm = 0; arm < 2; ++arm) {
    const std::string i = std::string(".").append(std::to_string(arm)), name = kArmNames[arm];
    add_figure(rows, summary, "flight after the " + name + " [s]", "flight_after_mean_s" + i, "flight_after_std_s" + i,
               "predicted_flight_after_s" + i);
    add_figure(rows, summary, "impact position, " + name + " [m]", "position_mean_m" + i, "position_std_m" + i,
               "predicted_position_m" + i);
    add_figure(rows, summary, "impact phase, " + name + " [rad]", "phase_mean_rad" + i, "phase_std_rad" + i,
               "predicted_phase_rad" + i, true);
  }
  if (rows.empty()) return "<p>No steady-state figures: the run made too few impacts.</p>";
  return "<p>Over the steady-state window (the last quarter of the impacts), beside the analytic "
         "prediction of the orbit the scenario aims at (docs/recording.md). Phase differences are taken modulo "
         "2 pi.</p>\n" +
         figure_table(rows);
}

std::string player_html() {
  return R"html(<div class="player" id="player">
<canvas id="player-canvas" width="960" height="600"></canvas>
<div class="player-status" id="player-status"></div>
<div class="player-controls">
<button type="button" id="player-previous" title="previous impact (left arrow)">&#9664;&#9664; impact</button>
<button type="button" id="player-play" title="play / pause (space)">play</button>
<button type="button" id="player-next" title="next impact (right arrow)">impact &#9654;&#9654;</button>
<input type="range" id="player-timeline" min="0" max="1000" step="1" value="0" aria-label="timeline">
<label>speed <select id="player-speed"><option value="0.1">0.1x</option><option value="0.25">0.25x</option>
<option value="0.5">0.5x</option><option value="1" selected>1x</option><option value="2">2x</option>
<option value="4">4x</option><option value="10">10x</option></select></label>
</div>
<p class="legend"><span class="swatch puck"></span>puck (the recorded truth, yellow bar: its spin)
<span class="swatch ghost"></span>ghost (the analytic model driven by the same commands)
<span class="swatch right-arm"></span>right arm (arm 0) <span class="swatch left-arm"></span>left arm (arm 1);
an arm flashes white when hit. Top view of the table plane, x right, y up the table.</p>
</div>)html";
}

}  // namespace

bool is_run_directory(const fs::path& dir) {
  return fs::is_regular_file(dir / "scenario.yaml");
}

Page run_page(const fs::path& dir, const std::string& display_dir, const ReportOptions& options) {
  const auto shown = [&](const char* name) { return (fs::path(display_dir) / name).string(); };
  Page page;
  page.kind = "run";
  page.title = "wiper run: " + dir.filename().string();
  if (fs::exists(dir / "summary.json")) {
    const JsonFile summary(dir / "summary.json", shown("summary.json"));
    page.title = "wiper run: " + summary.text("scenario");
    page.summary = outcome_html(summary);
    page.sections.push_back({"steady-state", "Steady state against the analytic prediction", steady_state_html(summary)});
  } else {
    page.summary = "<p class=\"outcome\">This run wrote no summary.json (output.write).</p>";
  }
  if (fs::exists(dir / "recording.json") || fs::exists(dir / "trajectory.csv")) {
    page.recording_json = recording_data_json(dir, display_dir);
    page.sections.push_back({"player", "Player", player_html()});
  }
  const fs::path video = !options.video.empty() ? options.video : dir / "video.mp4";
  if (fs::exists(video))
    page.sections.push_back({"video", "Video",
                             "<video controls preload=\"metadata\" src=\"" + escape(relative_url(video, dir)) +
                                 "\"></video>\n<p>" + escape(video.filename().string()) +
                                 ", drawn by <code>wiper render</code> (docs/rendering.md).</p>"});
  if (has_plots(dir)) page.sections.push_back({"plots", "Plots", plots_html(dir, display_dir)});
  page.sections.push_back({"scenario", "Resolved scenario (scenario.yaml)",
                           text_file_html(dir / "scenario.yaml", shown("scenario.yaml"))});
  page.sections.push_back({"files", "Files", file_list_html(dir)});
  return page;
}

}  // namespace wiper::html_report
