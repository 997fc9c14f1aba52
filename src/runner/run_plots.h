#pragma once
// The plots of a run directory, drawn by gnuplot from its CSV files:
//   flights.png           flight times against impact k, with the reference
//                         (Fig. 7.1's style) and the analytic prediction
//   impact_positions.png  where each impact hit its arm, per edge, with the
//                         orbit's predicted position
//   arms.png              the arms' positions against time (from trajectory.csv)

#include <filesystem>

#include "runner/scenario_run.h"

namespace wiper::runner {

struct PlotInputs {
  bool reference = false;   // reference.csv is in the directory
  bool trajectory = false;  // trajectory.csv is in the directory
};

void draw_run_plots(const std::filesystem::path& directory, const ScenarioRun& run, const PlotInputs& inputs);

}  // namespace wiper::runner
