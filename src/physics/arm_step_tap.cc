#include "physics/arm_step_tap.h"

#include <cmath>

#include "core/parameter_error.h"

namespace wiper::physics {

ArmStepTap::ArmStepTap(PhysicsPlant& plant)
    : plant_(plant), step_s_(plant.nominal_constants().tick_s), last_(plant.measure_arms()) {}

PlantStatus ArmStepTap::advance(double t_end_s, const ArmCommand& command,
                                std::vector<TrueImpact>& impacts) {
  // The plant holds the command's quadratic from the time of the call; stepping
  // it in pieces must keep that origin, so each piece gets the command re-based
  // to its own start (the same quadratic, Taylor-shifted).
  const double t0 = plant_.time_s();
  const long steps = std::lround((t_end_s - t0) / step_s_);
  PlantStatus status = PlantStatus::kRunning;
  for (long k = 0; k < steps && status == PlantStatus::kRunning; ++k) {
    const double tau = plant_.time_s() - t0;
    ArmCommand shifted = command;
    for (ArmSetpoint& s : shifted.arms) {
      s.position += s.velocity * tau + s.acceleration * tau * tau / 2;
      s.velocity += s.acceleration * tau;
    }
    const double t_next = k + 1 == steps ? t_end_s : t0 + static_cast<double>(k + 1) * step_s_;
    status = plant_.advance(t_next, shifted, impacts);
    const ArmMeasurement now = plant_.measure_arms();
    ArmStepSample sample;
    sample.t_s = now.t_s;
    const double dt = now.t_s - last_.t_s;
    for (std::size_t i = 0; i < 2; ++i) {
      sample.rate_radps[i] = now.arms[i].velocity;
      sample.acceleration_radps2[i] = dt > 0 ? (now.arms[i].velocity - last_.arms[i].velocity) / dt : 0.0;
      sample.drive_acceleration_radps2[i] = plant_.arm_drive_acceleration(static_cast<int>(i));
    }
    samples_.push_back(sample);
    last_ = now;
  }
  return status;
}

}  // namespace wiper::physics
