#include "runner/scenario_run.h"

#include <algorithm>
#include <memory>

#include "analytic/plants.h"
#include "controllers/registry.h"
#include "runner/plant_builder.h"
#include "runner/recording_plant.h"
#include "runner/sensed_plant.h"
#include "runner/steady_state.h"

namespace wiper::runner {

namespace {

// The analytic model that shadows a run, driven by the same commands: the
// exact planar model beside the physics (same geometry, puck radius included).
// The maps start only from an impact state, so nothing shadows a thrown puck
// on the exact planar model.
std::unique_ptr<Plant> shadow_plant(const scenario::Scenario& s, const ArmCommand* first_command,
                                    std::string& kind) {
  kind = "none";
  if (s.plant.kind != PlantKind::kWiper || s.plant.backend != scenario::Backend::kPhysics) return nullptr;
  scenario::Scenario planar = s;
  planar.plant.backend = scenario::Backend::kExactPlanar;
  kind = "exact-planar";
  return build_plant(planar, first_command);
}

// Done / total, clamped to [0, 1].
double fraction_of(double done, double total) { return total > 0 ? std::clamp(done / total, 0.0, 1.0) : 0.0; }

}  // namespace

ScenarioRun run_scenario(const scenario::Scenario& s, const ScenarioRunOptions& options) {
  ScenarioRun out;
  out.scenario = s;
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  std::unique_ptr<controllers::Controller> controller =
      registry.create(scenario::controller_spec(s), s.plant.kind);
  SensedPlant sensed;
  std::unique_ptr<Plant> shadow;
  try {
    // The runner asks the controller where the arms start, once, for the
    // plant and its shadow alike.
    const std::optional<ArmCommand> first = first_command_for(s, *controller);
    const ArmCommand* first_command = first ? &*first : nullptr;
    sensed = build_sensed_plant(s, first_command);
    if (options.record_frames) shadow = shadow_plant(s, first_command, out.ghost_kind);
  } catch (const closed_loop::ControllerStartFailure& failure) {
    out.result.outcome = closed_loop::RunOutcome::kControllerFault;
    out.result.reason = failure.what();
    out.verdict = "fault";
    return out;
  }

  Plant& plant = *sensed.plant;
  closed_loop::ClosedLoopOptions loop;
  loop.tick_s = s.controller.tick_s;
  loop.duration_s = s.stop.duration_s.value_or(1e9);
  loop.max_impacts = static_cast<int>(std::min<long long>(s.stop.impacts.value_or(1000000000LL), 1000000000LL));

  RecordingOptions recording;
  recording.frame_period_s = options.record_frames ? 1.0 / s.output.frame_rate_hz : 0.0;
  recording.shadow = shadow.get();
  if (options.progress) {
    // A few hundred reports per run at most, whatever its length.
    auto last = std::make_shared<double>(-1.0);
    const double t0 = plant.time_s();
    recording.progress = [&options, last, t0, loop](double t_s, std::size_t impacts) {
      const double by_time = fraction_of(t_s - t0, loop.duration_s);
      const double by_impacts = fraction_of(static_cast<double>(impacts), static_cast<double>(loop.max_impacts));
      const double fraction = std::max(by_time, by_impacts);
      if (fraction - *last >= 0.005) {
        *last = fraction;
        options.progress(fraction);
      }
    };
  }
  const double t_start = plant.time_s();
  RecordingPlant recorder(sensed.loop_plant(), recording);
  out.result = closed_loop::run_closed_loop(recorder, *controller, *sensed.sensor, scenario::controller_constants(s), loop);
  recorder.finish();
  out.frames = recorder.frames();
  out.ghost = recorder.ghost();
  out.impact_records = recorder.impact_records();
  out.steady = steady_state(s, out.result.true_impacts, t_start);
  out.verdict = verdict(out.result, out.steady);
  if (options.progress) options.progress(1.0);
  return out;
}

}  // namespace wiper::runner
