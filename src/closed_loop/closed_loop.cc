#include "closed_loop/closed_loop.h"

#include <cmath>
#include <exception>
#include <string>

namespace wiper::closed_loop {

const char* to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kCompleted: return "completed";
    case RunOutcome::kLost: return "lost";
    case RunOutcome::kControllerFault: return "controller-fault";
    case RunOutcome::kPlantFault: return "plant-fault";
    case RunOutcome::kSensorFault: return "sensor-fault";
  }
  return "?";
}

bool is_fault(RunOutcome outcome) {
  return outcome == RunOutcome::kControllerFault || outcome == RunOutcome::kPlantFault ||
         outcome == RunOutcome::kSensorFault;
}

namespace {

bool outside_range(const ArmCommand& command, const PlantConstants& constants) {
  for (int i = 0; i < constants.arm_count; ++i)
    if (command.arms[i].position < constants.arm_min[i] || command.arms[i].position > constants.arm_max[i])
      return true;
  return false;
}

// The arms cannot leave their range whatever a controller asks: clamp, and count.
ArmCommand within_range(ArmCommand command, const PlantConstants& constants) {
  for (int i = 0; i < constants.arm_count; ++i) {
    ArmSetpoint& s = command.arms[i];
    if (s.position < constants.arm_min[i]) s = {constants.arm_min[i], 0.0, 0.0};
    if (s.position > constants.arm_max[i]) s = {constants.arm_max[i], 0.0, 0.0};
  }
  return command;
}

// A part of the loop failed: which one, and why.
struct LoopFault {
  RunOutcome outcome;
  std::string reason;
};

// Runs `call`, turning its exception into the fault of the part it belongs to.
template <typename Call>
auto blame(RunOutcome part, const char* name, Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const std::exception& error) {
    throw LoopFault{part, std::string("the ") + name + " failed: " + error.what()};
  }
}

constexpr RunOutcome kController = RunOutcome::kControllerFault;
constexpr RunOutcome kPlant = RunOutcome::kPlantFault;
constexpr RunOutcome kSensor = RunOutcome::kSensorFault;

}  // namespace

ClosedLoopResult run_closed_loop(Plant& plant, controllers::Controller& controller,
                                 sensors::Sensor& sensor,
                                 const PlantConstants& controller_constants,
                                 const ClosedLoopOptions& options) {
  ClosedLoopResult result;
  const PlantConstants limits = plant.nominal_constants();
  const double t_start = plant.time_s();
  const double t_stop = t_start + options.duration_s;
  std::vector<sensors::Detection> ready;
  std::vector<TrueImpact> fresh;
  try {
    blame(kController, "controller", [&] { controller.reset(controller_constants, t_start); });
    // Ticks are counted, not accumulated, so that time carries no rounding drift.
    for (long tick = 0;; ++tick) {
      const double t = t_start + static_cast<double>(tick) * options.tick_s;
      if (t >= t_stop || static_cast<int>(result.true_impacts.size()) >= options.max_impacts) break;
      ready.clear();
      blame(kSensor, "sensor", [&] { sensor.collect(t, ready); });
      for (const sensors::Detection& detection : ready) {
        blame(kController, "controller", [&] { controller.on_impact(detection.event); });
        result.measured_impacts.push_back(detection.event);
        result.measured_reports.push_back(detection.true_impact);
      }
      const ArmMeasurement arms = blame(kPlant, "plant", [&] { return plant.measure_arms(); });
      ArmCommand command = blame(kController, "controller", [&] { return controller.on_tick(arms); });
      if (!is_finite(command, limits.arm_count)) {
        result.outcome = RunOutcome::kControllerFault;
        result.reason = "the controller returned a non-finite command at t = " + std::to_string(t) + " s";
        break;
      }
      if (outside_range(command, limits)) {
        ++result.clamped_commands;
        command = within_range(command, limits);
      }
      fresh.clear();
      const double t_next = t_start + static_cast<double>(tick + 1) * options.tick_s;
      const PlantStatus status = blame(kPlant, "plant", [&] { return plant.advance(t_next, command, fresh); });
      // The impacts happened whatever the sensor makes of them: recorded first.
      result.true_impacts.insert(result.true_impacts.end(), fresh.begin(), fresh.end());
      blame(kSensor, "sensor", [&] { sensor.observe(plant.time_s(), fresh); });
      if (status == PlantStatus::kLost) {
        result.outcome = RunOutcome::kLost;
        result.reason = plant.lost_reason();
        break;
      }
    }
  } catch (const LoopFault& fault) {
    result.outcome = fault.outcome;
    result.reason = fault.reason;
  }
  result.end_time_s = plant.time_s();
  return result;
}

}  // namespace wiper::closed_loop
