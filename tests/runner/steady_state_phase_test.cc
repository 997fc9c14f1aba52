// The impact phases of summary.json are the sinusoid's argument omega t + phi0,
// as the orbit's phases (6.58) are: a sinusoid shifted by phase_rad settles
// on the same orbit, shifted in time, and its phases must still match.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "runner/scenario_run.h"
#include "scenario/loader.h"

namespace wiper::runner {
namespace {

TEST(SteadyStatePhase, APhaseOffsetDoesNotMoveTheMeasuredImpactPhase) {
  for (double phase_rad : {0.0, 0.2, -0.2}) {
    scenario::LoadOptions options;
    options.overrides = {"controller.parameters.phase_rad=" + format_number(phase_rad)};
    const ScenarioRun run =
        run_scenario(scenario::load_scenario(WIPER_SCENARIO_DIR "/wiper_period_one_open_loop.yaml", options));
    ASSERT_EQ(run.verdict, "stabilised") << run.result.reason;
    for (int edge = 0; edge < 2; ++edge) {
      const double error = std::remainder(run.steady.phase_mean_rad[edge] - run.steady.predicted_phase_rad[edge], 2 * kPi);
      std::printf("[measured] phase_rad %+.1f, edge %d: phase %.6f rad, predicted %.6f rad\n", phase_rad, edge,
                  run.steady.phase_mean_rad[edge], run.steady.predicted_phase_rad[edge]);
      EXPECT_LT(std::abs(error), 1e-3);
    }
  }
}

}  // namespace
}  // namespace wiper::runner
