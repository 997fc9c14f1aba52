#pragma once
// Shared by the variants' tests: sinusoidal commands, the square wedge's
// table-frame geometry, and a loop that drives a plant tick by tick.

#include <cmath>
#include <functional>
#include <vector>

#include "plant/plant.h"

namespace wiper::physics::testing {

inline const double kCos45 = std::sqrt(0.5);

// A sin(omega t + phase) with its rate and acceleration, as a setpoint at t.
inline ArmSetpoint sinusoid(double amplitude_m, double omega_radps, double phase_rad, double t_s) {
  const double a = omega_radps * t_s + phase_rad;
  return {amplitude_m * std::sin(a), amplitude_m * omega_radps * std::cos(a),
          -amplitude_m * omega_radps * omega_radps * std::sin(a)};
}

// The table-frame point at heights (h_right, h_left) along n_r and n_l.
inline Eigen::Vector2d from_heights(double h_right, double h_left) {
  return {kCos45 * (h_left - h_right), kCos45 * (h_left + h_right)};
}

struct Drive {
  std::vector<TrueImpact> impacts;
  PlantStatus status = PlantStatus::kRunning;
  long ticks = 0;
};

// Advances `plant` one tick at a time with command(t) until `impacts` impacts,
// `max_ticks` ticks or the plant is lost.
inline Drive drive(Plant& plant, const std::function<ArmCommand(double)>& command, std::size_t impacts,
                   long max_ticks, double tick_s = 1e-3) {
  Drive run;
  const double t0 = plant.time_s();
  while (run.impacts.size() < impacts && run.ticks < max_ticks && run.status == PlantStatus::kRunning) {
    const double t = plant.time_s();
    // Ticks on a fixed grid from t0, so that no rounding drift accumulates.
    run.status = plant.advance(t0 + static_cast<double>(run.ticks + 1) * tick_s, command(t), run.impacts);
    ++run.ticks;
  }
  return run;
}

inline double realised_restitution(const TrueImpact& impact) {
  return -impact.normal_velocity_after / impact.normal_velocity_before;
}

}  // namespace wiper::physics::testing
