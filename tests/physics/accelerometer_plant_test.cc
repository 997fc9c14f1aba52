// The accelerometer-like impact sensor (sensors/accelerometer_sensor.h) on the
// full-mode Bullet plant: finite-mass arms on velocity servos, the registry's
// "sinusoidal" controller (6.62) at A = 9 deg, omega = 1.1 pi rad/s, the arms'
// rates tapped every physics step (physics/arm_step_tap.h). The loop is
// driven here by hand, in run_closed_loop's order (collect, on_impact,
// on_tick, advance, feed the sensor), to feed the sensor the tap's samples
// directly; scenarios do the same through runner/sensed_plant.h. The
// sensor gets each arm's drive acceleration (what its torque servo and weight
// alone did), so it listens to the contacts' kick alone, with the threshold
// derived from the slowest impact of interest (0.05 m/s at 0.3 m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "controllers/registry.h"
#include "physics/arm_geometry.h"
#include "physics/arm_step_tap.h"
#include "physics/physics_plant.h"
#include "start_on_command.h"
#include "sensors/accelerometer_sensor.h"

namespace wiper::physics {
namespace {

constexpr double kOmega = 1.1 * std::numbers::pi, kTick = 1e-3;

std::unique_ptr<controllers::Controller> sinusoidal() {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  controllers::ControllerSpec spec;
  spec.name = "sinusoidal";
  spec.parameters = {{"amplitude_deg", "9"}, {"omega_radps", std::to_string(kOmega)}};
  return registry.create(spec, PlantKind::kWiper);
}

// The arms start on the controller's first command, at its rate.
// The heavy arms of open_loop_orbit_test.cc, on which the orbit converges.
PhysicsPlantConfig full_plant(const ObjectState& puck) {
  PhysicsPlantConfig config;
  config.model.mode = PhysicsMode::kFull;
  config.model.arm.mass_kg = 4.0;
  config.model.motor.torque_limit_Nm = 20.0;
  config.t0_s = 0.72;
  config.puck = puck;
  test::start_arms_on_first_command(config, *sinusoidal());
  return config;
}

struct LoopRun {
  std::vector<TrueImpact> truth;
  std::vector<ImpactEvent> detected;
  std::string lost;
};

LoopRun drive(PhysicsPlant& plant, sensors::AccelerometerSensor& sensor, double duration_s) {
  ArmStepTap tap(plant);
  auto controller = sinusoidal();
  const double t0 = tap.time_s();
  controller->reset(tap.nominal_constants(), t0);
  LoopRun run;
  std::vector<ImpactEvent> ready;
  for (long tick = 0; static_cast<double>(tick) * kTick < duration_s; ++tick) {
    const double t = t0 + static_cast<double>(tick) * kTick;
    ready.clear();
    sensor.collect(t, ready);
    for (const ImpactEvent& e : ready) controller->on_impact(e);
    run.detected.insert(run.detected.end(), ready.begin(), ready.end());
    const ArmCommand command = controller->on_tick(tap.measure_arms());
    tap.clear_samples();
    const PlantStatus status = tap.advance(t0 + static_cast<double>(tick + 1) * kTick, command, run.truth);
    for (const ArmStepSample& s : tap.samples())
      for (int i = 0; i < 2; ++i)
        sensor.sample_rate(s.t_s, i, s.rate_radps[i], s.drive_acceleration_radps2[i]);
    if (status != PlantStatus::kRunning) {
      run.lost = tap.lost_reason();
      break;
    }
  }
  ready.clear();
  sensor.collect(t0 + duration_s + 1.0, ready);
  run.detected.insert(run.detected.end(), ready.begin(), ready.end());
  return run;
}

// Pairs each true impact with the first detection on its arm in [t, t + window].
struct Matching {
  int matched = 0, unmatched_truth = 0, spurious = 0;
  double worst_delay_s = 0, mean_delay_s = 0;
};
Matching match(const LoopRun& run, double window_s) {
  Matching m;
  std::vector<bool> used(run.detected.size(), false);
  for (const TrueImpact& impact : run.truth) {
    bool found = false;
    for (std::size_t j = 0; j < run.detected.size() && !found; ++j) {
      const double delay = run.detected[j].t_s - impact.t_s;
      if (used[j] || run.detected[j].arm != impact.arm || delay < 0 || delay > window_s) continue;
      used[j] = found = true;
      m.worst_delay_s = std::max(m.worst_delay_s, delay);
      m.mean_delay_s += delay;
    }
    found ? ++m.matched : ++m.unmatched_truth;
  }
  if (m.matched > 0) m.mean_delay_s /= m.matched;
  m.spurious = static_cast<int>(std::count(used.begin(), used.end(), false));
  return m;
}

// The throw of open_loop_orbit_test.cc: it converges to the period-one orbit.
const ObjectState kThrown{{0.0, 0.9}, {-1.2, 0.2}, 0.0};

sensors::AccelerometerSensorModel listening(const PhysicsModel& model) {
  sensors::SmallestImpact smallest;
  smallest.speed_mps = 0.05;
  smallest.distance_m = 0.3;
  smallest.puck_mass_kg = model.puck.mass_kg;
  smallest.arm_pivot_inertia_kgm2 = model.arm_pivot_inertia_kgm2();
  smallest.restitution = model.contact.restitution;
  smallest.step_s = model.step_s;
  sensors::AccelerometerSensorModel sensor;
  sensor.threshold_radps2 = sensors::impact_threshold_radps2(smallest);
  return sensor;
}

TEST(AccelerometerPlant, DetectsEveryImpactOfTheOrbitOnceWithinTwoSteps) {
  PhysicsPlant plant(full_plant(kThrown));
  const sensors::AccelerometerSensorModel model = listening(full_plant(kThrown).model);
  sensors::AccelerometerSensor sensor(model, 2);
  const LoopRun run = drive(plant, sensor, 60.0);
  ASSERT_TRUE(run.lost.empty()) << run.lost;
  ASSERT_GE(run.truth.size(), 60u);
  const Matching m = match(run, 5e-3);
  double slowest = 1e9;
  for (const TrueImpact& i : run.truth) slowest = std::min(slowest, -i.normal_velocity_before);
  std::printf("threshold %.3f rad/s^2; %zu impacts (slowest %.3f m/s), %zu detections: matched %d, "
              "missed %d, spurious %d; delay mean %.3f ms, worst %.3f ms\n",
              model.threshold_radps2, run.truth.size(), slowest, run.detected.size(), m.matched,
              m.unmatched_truth, m.spurious, 1e3 * m.mean_delay_s, 1e3 * m.worst_delay_s);
  EXPECT_EQ(m.matched, static_cast<int>(run.truth.size()));
  EXPECT_EQ(m.spurious, 0);  // no double detection: the servo's recovery is in the drive
  // The rate jump shows in the step after the one holding the impact.
  EXPECT_LE(m.worst_delay_s, 2 * kTick + 1e-9);
}

// A puck fired at the arm, held on its command on the incline (the servo
// carries its weight), at each speed of interest and two distances.
TEST(AccelerometerPlant, HearsEveryImpactFromFiveCentimetresToFiveMetresPerSecond) {
  PhysicsModel machine = full_plant(kThrown).model;
  const sensors::AccelerometerSensorModel model = listening(machine);
  for (double r : {0.3, 0.9}) {
    for (double speed : {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0}) {
      const ArmPose pose = arm_pose(machine, 0, 0.0, 0.0);
      const Eigen::Vector2d start =
          pose.pivot + r * pose.direction + (machine.puck.radius_m + 0.4 * speed * kTick) * pose.normal;
      PhysicsPlantConfig config;
      config.model = machine;
      config.puck = {start, -speed * pose.normal, 0.0};
      PhysicsPlant plant(config);
      ArmStepTap tap(plant);
      sensors::AccelerometerSensor sensor(model, 2);
      std::vector<TrueImpact> truth;
      std::vector<ImpactEvent> detected;
      for (int k = 0; k < 20 && truth.empty(); ++k) {
        tap.clear_samples();
        tap.advance(tap.time_s() + kTick, ArmCommand{}, truth);
        for (const ArmStepSample& s : tap.samples())
          for (int i = 0; i < 2; ++i)
            sensor.sample_rate(s.t_s, i, s.rate_radps[i], s.drive_acceleration_radps2[i]);
      }
      for (int k = 0; k < 3; ++k) {  // the kick is sampled one step later
        tap.clear_samples();
        tap.advance(tap.time_s() + kTick, ArmCommand{}, truth);
        for (const ArmStepSample& s : tap.samples())
          for (int i = 0; i < 2; ++i)
            sensor.sample_rate(s.t_s, i, s.rate_radps[i], s.drive_acceleration_radps2[i]);
      }
      sensor.collect(tap.time_s(), detected);
      ASSERT_FALSE(truth.empty()) << speed;
      std::printf("r %.1f m, %.2f m/s: %zu detections, residual peak %.2f rad/s^2 (threshold %.2f)\n",
                  r, -truth[0].normal_velocity_before, detected.size(), sensor.peak_high_pass(0),
                  model.threshold_radps2);
      ASSERT_EQ(detected.size(), 1u) << "r " << r << " speed " << speed;
      EXPECT_EQ(detected[0].arm, 0);
      EXPECT_GE(detected[0].t_s, truth[0].t_s);
      EXPECT_LE(detected[0].t_s, truth[0].t_s + 2 * kTick + 1e-9);
    }
  }
}

TEST(AccelerometerPlant, ServoMotionAloneNeverFires) {
  // The puck thrown up the table out of reach: 20 s of the 9 deg sinusoid
  // against in-plane gravity, and not one impact.
  PhysicsPlant plant(full_plant({{0.0, 0.4}, {0.0, 30.0}, 0.0}));
  const sensors::AccelerometerSensorModel model = listening(full_plant(kThrown).model);
  sensors::AccelerometerSensor sensor(model, 2);
  const LoopRun run = drive(plant, sensor, 20.0);
  ASSERT_TRUE(run.lost.empty()) << run.lost;
  ASSERT_TRUE(run.truth.empty());
  std::printf("no impact in 20 s: %zu detections; peak |residual| right %.2e left %.2e rad/s^2 "
              "(threshold %.3f)\n",
              run.detected.size(), sensor.peak_high_pass(0), sensor.peak_high_pass(1),
              model.threshold_radps2);
  EXPECT_TRUE(run.detected.empty());
  EXPECT_LT(std::max(sensor.peak_high_pass(0), sensor.peak_high_pass(1)), model.threshold_radps2 / 10);
}

TEST(AccelerometerPlant, SeededFaultsOnThePlant) {
  sensors::AccelerometerSensorModel model = listening(full_plant(kThrown).model);
  model.latency_s = 2e-3;
  model.jitter_s = 1e-3;
  model.miss_probability = 0.25;
  model.false_rate_hz = 0.5;
  model.seed = 5;
  PhysicsPlant plant(full_plant(kThrown));
  sensors::AccelerometerSensor sensor(model, 2);
  const LoopRun run = drive(plant, sensor, 60.0);  // sensorless: the run is the one above
  const Matching m = match(run, model.latency_s + model.jitter_s + 2 * kTick + 1e-9);
  const double missed = static_cast<double>(m.unmatched_truth) / static_cast<double>(run.truth.size());
  std::printf("%zu impacts: missed %.3f (model 0.25), %d spurious in 60 s (model 30), delay mean "
              "%.3f ms worst %.3f ms\n",
              run.truth.size(), missed, m.spurious, 1e3 * m.mean_delay_s, 1e3 * m.worst_delay_s);
  // 66 impacts: 16.5 missed expected (binomial sd 3.5); 30 false in 60 s (Poisson sd 5.5).
  EXPECT_EQ(sensor.crossings(), static_cast<int>(run.truth.size()));
  EXPECT_NEAR(missed, 0.25, 0.16);
  EXPECT_NEAR(m.spurious, 30, 17);
  EXPECT_GE(m.mean_delay_s, model.latency_s);
  EXPECT_LE(m.worst_delay_s, model.latency_s + model.jitter_s + 2 * kTick + 1e-9);
}

}  // namespace
}  // namespace wiper::physics
