#include "runner/sensed_plant.h"

#include "core/parameter_error.h"
#include "runner/plant_builder.h"
#include "sensors/accelerometer_sensor.h"
#include "sensors/impact_sensor.h"

namespace wiper::runner {

namespace {

// The tap's per-step samples, handed over once each.
class TapFeed final : public sensors::ArmMotionFeed {
 public:
  explicit TapFeed(physics::ArmStepTap& tap) : tap_(tap) {}
  void take(std::vector<sensors::ArmMotionSample>& samples) override {
    for (const physics::ArmStepSample& step : tap_.samples()) {
      sensors::ArmMotionSample sample;
      sample.t_s = step.t_s;
      for (std::size_t i = 0; i < step.rate_radps.size(); ++i) {
        sample.rate_radps[i] = step.rate_radps[i];
        sample.drive_acceleration_radps2[i] = step.drive_acceleration_radps2[i];
      }
      samples.push_back(sample);
    }
    tap_.clear_samples();
  }

 private:
  physics::ArmStepTap& tap_;
};

}  // namespace

SensedPlant build_sensed_plant(const scenario::Scenario& s, const ArmCommand* first_command) {
  SensedPlant out;
  if (s.sensor.kind == scenario::SensorKind::kContact) {
    out.plant = build_plant(s, first_command);
    out.sensor = std::make_unique<sensors::ImpactSensor>(s.sensor.contact, out.plant->nominal_constants().arm_count);
    return out;
  }
  if (s.plant.kind != PlantKind::kWiper || s.plant.backend != scenario::Backend::kPhysics || s.plant.ideal_physics)
    throw ParameterError("sensor.kind", "accelerometer", "the wiper plant on the physics backend in full mode",
                         "only its arms are kicked by the impacts");
  std::unique_ptr<physics::PhysicsPlant> physics = build_wiper_physics_plant(s, first_command);
  out.tap = std::make_unique<physics::ArmStepTap>(*physics);
  out.plant = std::move(physics);
  out.feed = std::make_unique<TapFeed>(*out.tap);
  out.sensor = std::make_unique<sensors::AccelerometerSensor>(
      s.sensor.accelerometer, out.plant->nominal_constants().arm_count, out.feed.get());
  return out;
}

}  // namespace wiper::runner
