#pragma once
// ArmStepTap: a PhysicsPlant seen one physics step at a time, recording the
// arms' rates and angular accelerations after every step, for sensors that
// listen to the arms themselves (sensors/accelerometer_sensor.h): with finite
// mass arms (PhysicsMode::kFull) an impact is a one-step jump of the arm's
// rate. It is itself a Plant (it forwards everything), so run_closed_loop or
// a hand-written loop can drive it unchanged.
//
//   outputs  samples(): per step, t and each arm's intrinsic rate,
//            (rate - previous rate) / step and the motor's own share of that
//            acceleration; clear_samples() after reading

#include <array>
#include <string>
#include <vector>

#include "physics/physics_plant.h"

namespace wiper::physics {

struct ArmStepSample {
  double t_s = 0;
  std::array<double, 2> rate_radps{};
  std::array<double, 2> acceleration_radps2{};
  // What the motor and the arm's weight alone gave it (RefiningWorld::
  // edge_drive_acceleration; NaN where unknown): the reference against which
  // an impact's kick stands out.
  std::array<double, 2> drive_acceleration_radps2{};
};

class ArmStepTap final : public Plant {
 public:
  explicit ArmStepTap(PhysicsPlant& plant);
  PlantConstants nominal_constants() const override { return plant_.nominal_constants(); }
  double time_s() const override { return plant_.time_s(); }
  ArmMeasurement measure_arms() const override { return plant_.measure_arms(); }
  // As PhysicsPlant::advance, one physics step at a time, with a sample per step.
  PlantStatus advance(double t_end_s, const ArmCommand& command,
                      std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return plant_.lost_reason(); }
  PlantSnapshot snapshot() const override { return plant_.snapshot(); }
  const std::vector<ImpactRecord>& impact_records() const override { return plant_.impact_records(); }

  const std::vector<ArmStepSample>& samples() const { return samples_; }
  void clear_samples() { samples_.clear(); }

 private:
  PhysicsPlant& plant_;
  double step_s_;
  ArmMeasurement last_;
  std::vector<ArmStepSample> samples_;
};

}  // namespace wiper::physics
