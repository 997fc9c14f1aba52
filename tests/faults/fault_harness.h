#pragma once
// What the fault tests share: a scenario from inline YAML, and one closed
// loop run of it with a given controller (built-in or plugin, in or out of
// process) on the plant and sensor the scenario names.


#include <memory>
#include <string>

#include "controllers/controller.h"
#include "controllers/registry.h"
#include "closed_loop/closed_loop.h"
#include "runner/plant_builder.h"
#include "scenario/loader.h"
#include "scenario/tree.h"
#include "sensors/impact_sensor.h"

namespace wiper::faults {

inline scenario::Scenario scenario_from(const std::string& yaml) {
  return scenario::scenario_from_tree(scenario::parse_yaml(yaml, "inline.yaml"), "inline");
}

inline std::unique_ptr<controllers::Controller> builtin_controller(const scenario::Scenario& s) {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  return registry.create(scenario::controller_spec(s), s.plant.kind);
}

// The loop as runner/scenario_run.cc runs it, without recording.
inline closed_loop::ClosedLoopResult run_loop(const scenario::Scenario& s, controllers::Controller& controller) {
  const std::optional<ArmCommand> first = runner::first_command_for(s, controller);
  const std::unique_ptr<Plant> plant = runner::build_plant(s, first ? &*first : nullptr);
  sensors::ImpactSensor sensor(s.sensor.contact, plant->nominal_constants().arm_count);
  closed_loop::ClosedLoopOptions loop;
  loop.tick_s = s.controller.tick_s;
  loop.duration_s = s.stop.duration_s.value_or(1e9);
  loop.max_impacts = static_cast<int>(s.stop.impacts.value_or(1000000000LL));
  return closed_loop::run_closed_loop(*plant, controller, sensor, scenario::controller_constants(s), loop);
}

inline closed_loop::ClosedLoopResult run_loop(const scenario::Scenario& s) {
  const auto controller = builtin_controller(s);
  return run_loop(s, *controller);
}

}  // namespace wiper::faults
