#pragma once
// One scenario, run: the plant the scenario asks for, its controller and
// sensor, the closed loop, and everything recorded on the way. This is what
// `wiper run`, `wiper sweep` (one cell) and `wiper compare` share; writing the
// run directory is run_directory.h's job.
//
//   input   a loaded Scenario (scenario/loader.h), options
//   output  ScenarioRun: the loop's result (outcome, reason, true and measured
//           impacts), the frames at output.frame_rate_hz, the ghost (a shadow
//           analytic plant driven by the same commands), the object's state
//           at each impact where the plant knows it, and the summary figures

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "plant/plant.h"
#include "closed_loop/closed_loop.h"
#include "runner/impact_pairing.h"
#include "scenario/scenario.h"

namespace wiper::runner {

struct ScenarioRunOptions {
  bool record_frames = true;   // frames and ghost at the scenario's frame rate
  // Called with the fraction of the run done (by time or impacts, whichever is
  // further), at most a few hundred times per run; for progress bars.
  std::function<void(double fraction)> progress;
};

// The figures of summary.json's "steady_state" (the last quarter of the run).
struct SteadyState {
  int impacts = 0;                                   // impacts in the window
  double flight_mean_s = NAN, flight_std_s = NAN;    // all flights
  // Per edge (right, left): the flights that START at an impact on that edge
  // (a period-two orbit alternates two flights).
  double flight_after_mean_s[2] = {NAN, NAN}, flight_after_std_s[2] = {NAN, NAN};
  // Per edge (right, left): mean and spread of the contact position and of the
  // impact phase omega t mod 2 pi (NAN without a sinusoidal omega).
  double position_mean_m[2] = {NAN, NAN}, position_std_m[2] = {NAN, NAN};
  double phase_mean_rad[2] = {NAN, NAN}, phase_std_rad[2] = {NAN, NAN};
  // The analytic prediction for the same figures, where the scenario names an
  // orbit (a sinusoidal controller's n, m): NAN otherwise.
  double predicted_flight_s = NAN;                   // the mean of the two below
  double predicted_flight_after_s[2] = {NAN, NAN};
  double predicted_position_m[2] = {NAN, NAN};
  double predicted_phase_rad[2] = {NAN, NAN};
};

struct ScenarioRun {
  scenario::Scenario scenario;
  closed_loop::ClosedLoopResult result;
  std::vector<PlantSnapshot> frames;          // empty unless record_frames
  std::string ghost_kind = "none";            // "map", "exact-planar" or "none"
  std::vector<std::optional<PlantSnapshot>> ghost;  // one per frame; empty once the shadow is lost
  // The plant's records of the object's state at its impacts; match them to
  // result.true_impacts with records_by_impact (impact_pairing.h).
  std::vector<ImpactRecord> impact_records;
  SteadyState steady;
  // Classification for sweeps: "stabilised" when each edge's flights in the
  // steady window spread by less than 1e-3 of their mean, "lost", "fault",
  // otherwise "completed".
  std::string verdict;
};

// Builds the plant, controller and sensor, runs the closed loop. Throws
// ParameterError (scenario problems) before anything runs; a lost object or a
// controller fault is an outcome, not an exception.
ScenarioRun run_scenario(const scenario::Scenario& scenario, const ScenarioRunOptions& options = {});

}  // namespace wiper::runner
