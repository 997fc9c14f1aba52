#pragma once
// The steady-state figures of a run (the last quarter of its true impacts) and
// the analytic prediction of the same figures from the orbit the scenario
// names: the sinusoid's (n, m) orbit of Section 6.4 for Wiper (6.44)-(6.58),
// the period-n orbit (3.7) for the ball.

#include <vector>

#include "plant/plant.h"
#include "runner/scenario_run.h"
#include "scenario/scenario.h"

namespace wiper::runner {

// Impact phases are the sinusoid's argument omega t + phi0 at the impacts,
// as the orbit's phases are; t_start_s is when the controller was reset.
SteadyState steady_state(const scenario::Scenario& scenario, const std::vector<TrueImpact>& impacts,
                         double t_start_s);

// "stabilised", "lost", "fault" or "completed" (scenario_run.h).
std::string verdict(const closed_loop::ClosedLoopResult& result, const SteadyState& steady);

}  // namespace wiper::runner
