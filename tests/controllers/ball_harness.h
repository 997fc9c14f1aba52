#pragma once
// A hand-driven harness for the blind ball laws: an arm that follows each
// command's quadratic exactly, measured impact times fed by the test, and the
// checks every tick must pass (finite, inside the arm's range).

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "controllers/ball_controller.h"
#include "controllers/registry.h"
#include "core/units.h"

namespace wiper::controllers::test {

inline constexpr double kG = 9.81, kTick = 1e-3;

// An arm that follows each command's quadratic exactly, with its history.
class Harness {
 public:
  Harness(const ControllerSpec& spec, PlantKind kind, PlantConstants constants)
      : constants_(constants) {
    ControllerRegistry registry;
    register_builtin_controllers(registry);
    controller = registry.create(spec, kind);
    controller->reset(constants_, 0.0);
  }
  void impact(double t_s, int arm = 0) { events_.push_back({t_s, arm}); }
  void run_until(double t_end) {
    while (now() < t_end - 1e-12) step();
  }
  double now() const { return static_cast<double>(ticks_) * kTick; }
  // The arm's exact position and rate at t (the command in force then).
  ArmSample arm_at(double t, int arm = 0) const {
    size_t j = 0;
    while (j + 1 < history_.size() && history_[j + 1].first <= t) ++j;
    const ArmSetpoint& s = history_[j].second.arms[arm];
    const double tau = t - history_[j].first;
    return {s.position + s.velocity * tau + 0.5 * s.acceleration * tau * tau, s.velocity + s.acceleration * tau};
  }
  const ArmCommand& last() const { return history_.back().second; }
  std::unique_ptr<Controller> controller;

 private:
  void step() {
    const double t = now();
    for (auto it = events_.begin(); it != events_.end();) {
      if (it->t_s <= t) {
        controller->on_impact(*it);
        it = events_.erase(it);
      } else {
        ++it;
      }
    }
    ArmMeasurement measurement;
    measurement.t_s = t;
    measurement.arm_count = constants_.arm_count;
    for (int i = 0; i < constants_.arm_count; ++i)
      measurement.arms[i] = history_.empty() ? ArmSample{} : arm_at(t, i);
    const ArmCommand command = controller->on_tick(measurement);
    ASSERT_TRUE(is_finite(command, constants_.arm_count)) << "t = " << t;
    for (int i = 0; i < constants_.arm_count; ++i) {
      ASSERT_GE(command.arms[i].position, constants_.arm_min[i]);
      ASSERT_LE(command.arms[i].position, constants_.arm_max[i]);
    }
    history_.push_back({t, command});
    ++ticks_;
  }
  PlantConstants constants_;
  std::vector<ImpactEvent> events_;
  std::vector<std::pair<double, ArmCommand>> history_;
  long ticks_ = 0;
};

inline PlantConstants ball_constants(double e = 0.7) {
  PlantConstants constants;
  constants.kind = PlantKind::kBall;
  constants.arm_count = 1;
  constants.g_mps2 = kG;
  constants.restitution = e;
  constants.arm_min = {-5.0, -5.0};
  constants.arm_max = {5.0, 5.0};
  return constants;
}

// Impact instants near the fallback sinusoid's impact phase (HolmesSinusoid,
// started at its trough at t = 0), slightly off: where a ball would meet it.
inline std::pair<double, double> fallback_impacts(double e, double flight) {
  const HolmesSinusoid s = HolmesSinusoid::period_one(e, kG, flight, 0.0, 0.0);
  const double t = (s.phase_rad + kPi / 2) / s.omega_radps + flight;
  return {t + 0.0031, t + flight - 0.0017};
}

inline ControllerSpec ball_spec(const std::string& name, std::map<std::string, std::string> parameters,
                         std::vector<ReferenceSegment> reference) {
  ControllerSpec spec;
  spec.name = name;
  spec.parameters = std::move(parameters);
  spec.reference = ReferenceSchedule(std::move(reference));
  return spec;
}

}  // namespace wiper::controllers::test
