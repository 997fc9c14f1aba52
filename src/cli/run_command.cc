#include "cli/run_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/analysis_report.h"
#include "cli/exit_codes.h"
#include "runner/plant_builder.h"
#include "controllers/registry.h"
#include "core/parameter_error.h"
#include "report/atomic_file.h"
#include "report/csv_table.h"
#include "report/gnuplot_figure.h"
#include "run/closed_loop.h"
#include "scenario/loader.h"
#include "scenario/writer.h"
#include "sensors/impact_sensor.h"

namespace wiper::cli {

namespace {

struct RunRequest {
  std::filesystem::path scenario_file;
  std::filesystem::path out_dir;
  std::vector<std::string> overrides;
  bool json = false;
};

std::string impacts_csv(const run::ClosedLoopResult& result) {
  report::CsvTable table({"source", "k", "t_s", "arm", "contact_position_m", "normal_velocity_before_mps",
                          "normal_velocity_after_mps", "arm_position", "arm_velocity"});
  int k = 0;
  for (const TrueImpact& i : result.true_impacts)
    table.add_row().add("true").add(++k).add(i.t_s).add(i.arm).add(i.contact_position)
        .add(i.normal_velocity_before).add(i.normal_velocity_after).add(i.arm_position).add(i.arm_velocity);
  k = 0;
  for (const ImpactEvent& e : result.measured_impacts)
    table.add_row().add("measured").add(++k).add(e.t_s).add(e.arm).add(NAN).add(NAN).add(NAN).add(NAN).add(NAN);
  return table.to_string();
}

// Mean and standard deviation of the flight times over the last quarter of the
// run: the steady state, if there is one.
std::pair<double, double> steady_flights(const std::vector<TrueImpact>& impacts) {
  if (impacts.size() < 8) return {NAN, NAN};
  const size_t first = impacts.size() - impacts.size() / 4;
  double sum = 0, square = 0;
  for (size_t i = first; i < impacts.size(); ++i) {
    const double flight = impacts[i].t_s - impacts[i - 1].t_s;
    sum += flight;
    square += flight * flight;
  }
  const double n = static_cast<double>(impacts.size() - first);
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, square / n - mean * mean))};
}

void draw_flights(const std::filesystem::path& dir) {
  report::GnuplotFigure figure;
  figure.title = "Flight times between successive true impacts";
  figure.x_label = "impact k";
  figure.y_label = "flight time [s]";
  // The flight is the difference of successive true impact times.
  figure.plot_command =
      "prev = NaN\nplot 'impacts.csv' skip 1 using 2:(strcol(1) eq 'true' ? (d = $3 - prev, prev = $3, d) : 1/0) "
      "with points pt 2 lc rgb 'black' title 'true flights'";
  report::render_figure(figure, dir, "flights");
}

int run_scenario(const RunRequest& request) {
  scenario::LoadOptions options;
  options.overrides = request.overrides;
  options.check_runnable = true;
  const scenario::Scenario s = scenario::load_scenario(request.scenario_file, options);
  std::unique_ptr<Plant> plant = runner::build_plant(s);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  std::unique_ptr<controllers::Controller> controller =
      registry.create(scenario::controller_spec(s), s.plant.kind);
  const std::filesystem::path dir = !request.out_dir.empty() ? request.out_dir
                                    : !s.output.directory.empty() ? std::filesystem::path(s.output.directory)
                                                                  : std::filesystem::path("out") / s.name;
  report::ensure_directory(dir);
  report::write_file_atomically(dir / "scenario.yaml", scenario::to_yaml(s));

  sensors::ImpactSensor sensor(s.sensor, plant->nominal_constants().arm_count);
  run::ClosedLoopOptions loop;
  loop.tick_s = s.controller.tick_s;
  loop.duration_s = s.stop.duration_s.value_or(1e9);
  loop.max_impacts = static_cast<int>(s.stop.impacts.value_or(1000000000LL));
  const run::ClosedLoopResult result =
      run::run_closed_loop(*plant, *controller, sensor, scenario::controller_constants(s), loop);

  report::write_file_atomically(dir / "impacts.csv", impacts_csv(result));
  const auto [flight_mean, flight_std] = steady_flights(result.true_impacts);
  Json summary{{"scenario", s.name},
               {"outcome", run::to_string(result.outcome)},
               {"reason", result.reason},
               {"true_impacts", result.true_impacts.size()},
               {"measured_impacts", result.measured_impacts.size()},
               {"end_time_s", result.end_time_s},
               {"clamped_commands", result.clamped_commands},
               {"steady_flight_mean_s", flight_mean},
               {"steady_flight_std_s", flight_std}};
  report::write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  if (result.true_impacts.size() >= 2) draw_flights(dir);
  std::cout << (request.json ? summary.dump(2) + "\n"
                             : "run " + s.name + ": " + run::to_string(result.outcome) +
                                   (result.reason.empty() ? "" : " (" + result.reason + ")") + ", " +
                                   std::to_string(result.true_impacts.size()) + " impacts; wrote " +
                                   dir.string() + "\n");
  if (result.outcome == run::RunOutcome::kLost) return kExitPuckLost;
  if (result.outcome == run::RunOutcome::kControllerFault) return kExitFailure;
  return kExitOk;
}

}  // namespace

void register_run_command(CLI::App& parent, std::function<int()>& action) {
  auto request = std::make_shared<RunRequest>();
  CLI::App* command = parent.add_subcommand("run", "Run a scenario file: the main job");
  command->add_option("scenario", request->scenario_file, "a scenario file (docs/scenarios.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", request->out_dir, "the run directory (default: the scenario's output.directory)");
  command->add_option("--set", request->overrides, "override a key: --set controller.parameters.kappa_fb=0.3");
  command->add_flag("--json", request->json, "print the summary as JSON");
  command->callback([&action, request] { action = [request] { return run_scenario(*request); }; });
}

}  // namespace wiper::cli
