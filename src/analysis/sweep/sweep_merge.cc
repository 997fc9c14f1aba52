#include "analysis/sweep/sweep_merge.h"

#include <algorithm>
#include <map>

#include "analysis/sweep/cell_store.h"
#include "analysis/sweep/stability_map.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"

namespace wiper::sweep {

namespace fs = std::filesystem;

namespace {

// Every key that `pick` gives any cell, in first-seen order.
std::vector<std::string> keys_of(const std::vector<PlannedCell>& plan, KeyValues PlannedCell::*pick) {
  std::vector<std::string> keys;
  for (const PlannedCell& cell : plan)
    for (const auto& [key, text] : cell.*pick)
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  return keys;
}

std::string value_of(const KeyValues& values, const std::string& key) {
  for (const auto& [k, text] : values)
    if (k == key) return text;
  return "";
}

}  // namespace

CollectedCells collect_cells(const std::vector<PlannedCell>& plan, const std::vector<fs::path>& directories) {
  CollectedCells collected;
  for (const PlannedCell& cell : plan) {
    std::optional<CellResult> record;
    for (const fs::path& directory : directories)
      if ((record = finished_cell(directory, cell))) break;
    if (record) collected.cells.push_back(std::move(*record));
    else collected.missing.push_back(cell.index);
  }
  return collected;
}

std::string sweep_csv(const SweepSpec& spec, const std::vector<PlannedCell>& plan,
                      const std::vector<CellResult>& cells) {
  const std::vector<std::string> varied = spec.varied_keys();
  const std::vector<std::string> derived = keys_of(plan, &PlannedCell::derived);
  std::vector<std::string> header = {"index", "hash"};
  header.insert(header.end(), varied.begin(), varied.end());
  for (const std::string& key : derived) header.push_back("derived:" + key);
  for (const char* column :
       {"outcome", "verdict", "true_impacts", "end_time_s", "steady_impacts", "flight_mean_s", "flight_std_s",
        "predicted_flight_s", "flight_after_right_s", "flight_after_left_s", "predicted_flight_after_right_s",
        "predicted_flight_after_left_s", "position_right_m", "position_left_m", "predicted_position_right_m",
        "predicted_position_left_m", "phase_right_rad", "phase_left_rad", "predicted_phase_right_rad",
        "predicted_phase_left_rad", "reason"})
    header.emplace_back(column);
  report::CsvTable table(header);
  for (const CellResult& c : cells) {
    auto& row = table.add_row();
    row.add(c.index).add(c.hash);
    for (const std::string& key : varied) row.add(value_of(c.values, key));
    for (const std::string& key : derived) row.add(value_of(c.derived, key));
    const runner::SteadyState& s = c.steady;
    row.add(c.outcome).add(c.verdict).add(static_cast<double>(c.true_impacts)).add(c.end_time_s).add(s.impacts);
    row.add(s.flight_mean_s).add(s.flight_std_s).add(s.predicted_flight_s);
    row.add(s.flight_after_mean_s[0]).add(s.flight_after_mean_s[1]);
    row.add(s.predicted_flight_after_s[0]).add(s.predicted_flight_after_s[1]);
    row.add(s.position_mean_m[0]).add(s.position_mean_m[1]);
    row.add(s.predicted_position_m[0]).add(s.predicted_position_m[1]);
    row.add(s.phase_mean_rad[0]).add(s.phase_mean_rad[1]);
    row.add(s.predicted_phase_rad[0]).add(s.predicted_phase_rad[1]);
    row.add(c.reason);
  }
  return table.to_string();
}

MergeReport merge_sweep(const SweepSpec& spec, const std::vector<PlannedCell>& plan, const std::vector<fs::path>& from,
                        const fs::path& out_dir, bool draw) {
  std::vector<fs::path> directories = {out_dir};
  directories.insert(directories.end(), from.begin(), from.end());
  const CollectedCells collected = collect_cells(plan, directories);
  MergeReport report;
  report.cells = static_cast<int>(plan.size());
  report.finished = static_cast<int>(collected.cells.size());
  report.missing = collected.missing;
  report::ensure_directory(out_dir);
  report::write_file_atomically(out_dir / "sweep.csv", sweep_csv(spec, plan, collected.cells));
  report.files.push_back("sweep.csv");
  std::map<std::string, int> verdicts;
  for (const CellResult& c : collected.cells) ++verdicts[c.verdict];
  nlohmann::json& summary = report.summary;
  summary = {{"sweep", spec.name},
             {"cells", report.cells},
             {"finished", report.finished},
             {"missing", collected.missing.size()},
             {"verdicts", verdicts}};
  if (!spec.map.x_key.empty() && !spec.map.y_key.empty()) {
    const std::vector<MapCell> cells = map_cells(spec, plan, collected.cells);
    summary["map"] = {{"x", spec.map.x_key}, {"y", spec.map.y_key}, {"analytic", to_string(spec.map.analytic)}, {"model", to_string(spec.map.model)}};
    if (spec.map.analytic != AnalyticRegion::kNone) summary["map"]["agreement"] = agreement_summary(cells);
    const auto files = write_stability_map(spec, plan, cells, out_dir, draw);
    report.files.insert(report.files.end(), files.begin(), files.end());
  }
  report::write_file_atomically(out_dir / "sweep.json", summary.dump(2) + "\n");
  report.files.push_back("sweep.json");
  return report;
}

}  // namespace wiper::sweep
