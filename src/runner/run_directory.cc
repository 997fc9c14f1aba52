#include "runner/run_directory.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "physics/physics_model.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "runner/run_plots.h"
#include "scenario/writer.h"

namespace wiper::runner {

namespace {

using scenario::OutputItem;
using Json = nlohmann::json;

bool wants(const scenario::Scenario& s, OutputItem item) {
  const auto& write = s.output.write;
  return std::find(write.begin(), write.end(), item) != write.end();
}

// NaN as JSON null: a figure that does not exist for this run.
Json number_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }
Json pair_or_null(const double (&values)[2]) { return Json::array({number_or_null(values[0]), number_or_null(values[1])}); }

// Which detection reports each true impact, and which true impact each
// detection reports (sensors/sensor.h), as 1-based k; 0 for none.
struct DetectionMatch {
  std::vector<int> measured_of_true, true_of_measured;
  int missed() const { return static_cast<int>(std::count(measured_of_true.begin(), measured_of_true.end(), 0)); }
  int spurious() const { return static_cast<int>(std::count(true_of_measured.begin(), true_of_measured.end(), 0)); }
};

DetectionMatch match_detections(const closed_loop::ClosedLoopResult& result) {
  DetectionMatch match;
  match.measured_of_true.assign(result.true_impacts.size(), 0);
  match.true_of_measured.assign(result.measured_impacts.size(), 0);
  for (std::size_t j = 0; j < result.measured_reports.size() && j < result.measured_impacts.size(); ++j) {
    const int reported = result.measured_reports[j];
    if (reported < 0 || static_cast<std::size_t>(reported) >= result.true_impacts.size()) continue;
    match.true_of_measured[j] = reported + 1;
    int& first = match.measured_of_true[static_cast<std::size_t>(reported)];
    if (first == 0) first = static_cast<int>(j + 1);
  }
  return match;
}

// A k, or nan for none.
double k_or_nan(int k) { return k > 0 ? static_cast<double>(k) : NAN; }

// One layout for every plant (docs/recording.md): the object's state where the
// plant recorded it for this impact, nan where not (the maps, measured rows);
// last, the k of the matching row of the other source.
std::string impacts_csv(const ScenarioRun& run, bool true_rows, bool measured_rows) {
  report::CsvTable table({"source", "k", "t_s", "arm", "contact_position_m", "normal_velocity_before_mps",
                          "normal_velocity_after_mps", "arm_position", "arm_velocity", "x_m", "y_m", "vx_before_mps",
                          "vy_before_mps", "spin_before_radps", "vx_after_mps", "vy_after_mps", "spin_after_radps",
                          "matching_k"},
                         "nan");
  const DetectionMatch match = match_detections(run.result);
  const auto add_states = [](report::CsvTable::Row& row, const ImpactRecord* r) {
    if (!r) {
      for (int column = 0; column < 8; ++column) row.add(NAN);
      return;
    }
    row.add(r->after.position.x()).add(r->after.position.y()).add(r->before.velocity.x())
        .add(r->before.velocity.y()).add(r->before.spin_radps).add(r->after.velocity.x())
        .add(r->after.velocity.y()).add(r->after.spin_radps);
  };
  const std::vector<TrueImpact>& impacts = run.result.true_impacts;
  if (true_rows) {
    const std::vector<const ImpactRecord*> states = records_by_impact(impacts, run.impact_records);
    for (std::size_t k = 0; k < impacts.size(); ++k) {
      const TrueImpact& i = impacts[k];
      report::CsvTable::Row& row = table.add_row();
      row.add("true").add(static_cast<int>(k + 1)).add(i.t_s).add(i.arm).add(i.contact_position)
          .add(i.normal_velocity_before).add(i.normal_velocity_after).add(i.arm_position).add(i.arm_velocity);
      add_states(row, states[k]);
      row.add(k_or_nan(match.measured_of_true[k]));
    }
  }
  int k = 0;
  if (measured_rows)
    for (const ImpactEvent& e : run.result.measured_impacts) {
      report::CsvTable::Row& row = table.add_row();
      row.add("measured").add(++k).add(e.t_s).add(e.arm).add(NAN).add(NAN).add(NAN).add(NAN).add(NAN);
      add_states(row, nullptr);
      row.add(k_or_nan(match.true_of_measured[static_cast<std::size_t>(k - 1)]));
    }
  return table.to_string();
}

std::string trajectory_csv(const ScenarioRun& run) {
  report::CsvTable table({"frame", "t_s", "x_m", "y_m", "vx_mps", "vy_mps", "spin_rad", "arm0", "arm1",
                          "ghost_x_m", "ghost_y_m"},
                         "nan");
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const PlantSnapshot& f = run.frames[i];
    const std::optional<PlantSnapshot>& ghost = i < run.ghost.size() ? run.ghost[i] : std::nullopt;
    table.add_row().add(static_cast<int>(i)).add(f.t_s).add(f.x_m).add(f.y_m).add(f.vx_mps).add(f.vy_mps)
        .add(f.spin_rad).add(f.arm_position[0]).add(f.arm_count > 1 ? f.arm_position[1] : NAN)
        .add(ghost ? ghost->x_m : NAN).add(ghost ? ghost->y_m : NAN);
  }
  return table.to_string();
}

// What a renderer needs to draw the machine to the physics' own sizes.
Json geometry_json(const scenario::PlantSpec& plant) {
  const physics::PhysicsModel defaults;
  const bool ball = plant.kind == PlantKind::kBall, square = plant.kind == PlantKind::kSquareWedge;
  const double length = ball ? 0.3 : square ? 0.6 : plant.arm_length_m;
  const double half_width = ball ? length / 2 : plant.pivot_separation_m / 2 + length * std::sin(plant.theta_rad);
  const double height = ball ? 1.0 : length * std::cos(plant.theta_rad);
  const double margin = 0.1;
  return Json{{"theta_rad", plant.theta_rad},
              {"incline_rad", plant.incline_rad},
              {"pivot_separation_m", plant.pivot_separation_m},
              {"arm_length_m", length},
              {"arm_width_m", defaults.arm.width_m},
              {"arm_height_m", defaults.arm.height_m},
              {"puck_radius_m", plant.puck_radius_m},
              {"puck_thickness_m", plant.backend == scenario::Backend::kPhysics ? plant.puck_thickness_m
                                                                                : defaults.puck.thickness_m},
              {"table_width_m", 2 * (half_width + margin)},
              {"table_length_m", height + 2 * margin},
              {"table_origin_y_m", -margin}};
}

Json recording_json(const ScenarioRun& run) {
  const scenario::Scenario& s = run.scenario;
  return Json{{"format", "wiper-recording"},
              {"version", 1},
              {"plant", to_string(s.plant.kind)},
              {"backend", scenario::to_string(s.plant.backend)},
              {"frame_rate_hz", s.output.frame_rate_hz},
              {"frames", run.frames.size()},
              {"t0_s", run.frames.empty() ? 0.0 : run.frames.front().t_s},
              {"end_time_s", run.result.end_time_s},
              {"outcome", run.verdict},
              {"ghost", run.ghost_kind},
              {"geometry", geometry_json(s.plant)}};
}

std::string reference_csv(const ScenarioRun& run) {
  report::CsvTable table({"k", "reference_flight_s"}, "nan");
  const int count = static_cast<int>(run.result.true_impacts.size());
  for (int k = 2; k <= std::max(count, 2); ++k) table.add_row().add(k).add(run.scenario.reference.flight_time_s(k));
  return table.to_string();
}

}  // namespace

Json summary_json(const ScenarioRun& run) {
  const SteadyState& st = run.steady;
  const DetectionMatch match = match_detections(run.result);
  return Json{{"scenario", run.scenario.name},
              {"outcome", run.verdict},
              {"loop_outcome", closed_loop::to_string(run.result.outcome)},
              {"reason", run.result.reason},
              {"true_impacts", run.result.true_impacts.size()},
              {"measured_impacts", run.result.measured_impacts.size()},
              {"missed_impacts", match.missed()},
              {"false_detections", match.spurious()},
              {"end_time_s", run.result.end_time_s},
              {"clamped_commands", run.result.clamped_commands},
              {"steady_state",
               {{"impacts", st.impacts},
                {"flight_mean_s", number_or_null(st.flight_mean_s)},
                {"flight_std_s", number_or_null(st.flight_std_s)},
                {"predicted_flight_s", number_or_null(st.predicted_flight_s)},
                {"flight_after_mean_s", pair_or_null(st.flight_after_mean_s)},
                {"flight_after_std_s", pair_or_null(st.flight_after_std_s)},
                {"predicted_flight_after_s", pair_or_null(st.predicted_flight_after_s)},
                {"position_mean_m", pair_or_null(st.position_mean_m)},
                {"position_std_m", pair_or_null(st.position_std_m)},
                {"predicted_position_m", pair_or_null(st.predicted_position_m)},
                {"phase_mean_rad", pair_or_null(st.phase_mean_rad)},
                {"phase_std_rad", pair_or_null(st.phase_std_rad)},
                {"predicted_phase_rad", pair_or_null(st.predicted_phase_rad)}}}};
}

void write_run_directory(const ScenarioRun& run, const std::filesystem::path& dir) {
  const scenario::Scenario& s = run.scenario;
  report::ensure_directory(dir);
  report::write_file_atomically(dir / "scenario.yaml", scenario::to_yaml(s));
  const bool true_rows = wants(s, OutputItem::kImpacts), measured_rows = wants(s, OutputItem::kDetections);
  if (true_rows || measured_rows)
    report::write_file_atomically(dir / "impacts.csv", impacts_csv(run, true_rows, measured_rows));
  const bool trajectory = wants(s, OutputItem::kTrajectory) && !run.frames.empty();
  if (trajectory) {
    report::write_file_atomically(dir / "trajectory.csv", trajectory_csv(run));
    report::write_file_atomically(dir / "recording.json", recording_json(run).dump(2) + "\n");
  }
  const bool reference = !s.reference.empty();
  if (reference) report::write_file_atomically(dir / "reference.csv", reference_csv(run));
  if (wants(s, OutputItem::kSummary))
    report::write_file_atomically(dir / "summary.json", summary_json(run).dump(2) + "\n");
  if (wants(s, OutputItem::kFigures) && true_rows) {
    // The plots read the files above: flights and positions need the true impacts.
    draw_run_plots(dir, run, {reference, trajectory});
  }
}

}  // namespace wiper::runner
