#include "closed_loop/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "analytic/plants.h"

namespace wiper::closed_loop {
namespace {

// A controller that holds its arms and remembers what it was given.
class Recorder : public controllers::Controller {
 public:
  void reset(const PlantConstants& constants, double) override { constants_ = constants; }
  void on_impact(const ImpactEvent& event) override { events.push_back({event, last_tick_s}); }
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    last_tick_s = arms.t_s;
    ++ticks;
    return command;
  }
  struct Delivery {
    ImpactEvent event;
    double delivered_after_tick_s;
  };
  std::vector<Delivery> events;
  double last_tick_s = -1;
  long ticks = 0;
  ArmCommand command;
  PlantConstants constants_;
};

analytic::BallPlant dropped_ball(double e = 0.9, double height_m = 0.4,
                                 analytic::BallDynamicsKind dynamics = analytic::BallDynamicsKind::kExact) {
  analytic::BallPlantConfig config;
  config.dynamics = dynamics;
  config.model.restitution = e;
  config.ball_height_m = height_m;
  return analytic::BallPlant(config);
}

TEST(ClosedLoop, DeliversEachMeasuredImpactAtTheNextTick) {
  auto plant = dropped_ball();
  Recorder controller;
  sensors::ImpactSensorModel model;
  model.latency_s = 2.5e-3;
  sensors::ImpactSensor sensor(model, 1);
  ClosedLoopOptions options;
  options.duration_s = 3.0;
  const ClosedLoopResult result =
      run_closed_loop(plant, controller, sensor, plant.nominal_constants(), options);
  EXPECT_EQ(result.outcome, RunOutcome::kCompleted);
  ASSERT_GE(result.true_impacts.size(), 3u);
  ASSERT_EQ(controller.events.size(), result.measured_impacts.size());
  for (size_t i = 0; i < controller.events.size(); ++i) {
    const double detected = controller.events[i].event.t_s;
    EXPECT_NEAR(detected, result.true_impacts[i].t_s + 2.5e-3, 1e-12);
    // Delivered before the first tick at or after the detection, not earlier.
    const double tick_after = controller.events[i].delivered_after_tick_s + options.tick_s;
    EXPECT_GE(tick_after + 1e-12, detected);
    EXPECT_LT(tick_after, detected + options.tick_s + 1e-12);
  }
  EXPECT_EQ(controller.ticks, 3000);
}

class NaNController : public Recorder {
  ArmCommand on_tick(const ArmMeasurement&) override {
    ArmCommand broken;
    broken.arms[0].position = std::numeric_limits<double>::quiet_NaN();
    return broken;
  }
};

class ThrowingController : public Recorder {
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    if (arms.t_s > 0.5) throw std::runtime_error("broken");
    return {};
  }
};

TEST(ClosedLoop, AControllerFaultEndsTheRunWithAReason) {
  for (int which = 0; which < 2; ++which) {
    auto plant = dropped_ball();
    NaNController nan;
    ThrowingController thrower;
    controllers::Controller& controller = which == 0 ? static_cast<controllers::Controller&>(nan) : thrower;
    sensors::ImpactSensor sensor({}, 1);
    const ClosedLoopResult result =
        run_closed_loop(plant, controller, sensor, plant.nominal_constants(), {});
    EXPECT_EQ(result.outcome, RunOutcome::kControllerFault);
    EXPECT_NE(result.reason.find(which == 0 ? "non-finite" : "broken"), std::string::npos) << result.reason;
  }
}

TEST(ClosedLoop, ClampsCommandsOutsideTheArmRange) {
  auto plant = dropped_ball(0.9, 2.0);  // high enough not to meet the paddle in 0.1 s
  Recorder controller;
  controller.command.arms[0].position = 2.0;  // the paddle's range is [-0.5, 0.5]
  sensors::ImpactSensor sensor({}, 1);
  ClosedLoopOptions options;
  options.duration_s = 0.1;
  const ClosedLoopResult result =
      run_closed_loop(plant, controller, sensor, plant.nominal_constants(), options);
  EXPECT_EQ(result.clamped_commands, 100);
  EXPECT_DOUBLE_EQ(plant.measure_arms().arms[0].position, 0.5);
}

TEST(ClosedLoop, ALostPlantEndsTheRunAndKeepsTheRecord) {
  // e = 0: the ball leaves its first impact with no speed, which the
  // small-amplitude map cannot fly.
  auto plant = dropped_ball(0.0, 0.4, analytic::BallDynamicsKind::kMap);
  Recorder controller;
  sensors::ImpactSensor sensor({}, 1);
  const ClosedLoopResult result =
      run_closed_loop(plant, controller, sensor, plant.nominal_constants(), {});
  EXPECT_EQ(result.outcome, RunOutcome::kLost);
  EXPECT_NE(result.reason.find("downward"), std::string::npos) << result.reason;
  EXPECT_EQ(result.true_impacts.size(), 1u);
}

// A plant that fails at its n-th step, after the ball's real steps before it.
class FailingPlant final : public Plant {
 public:
  FailingPlant(Plant& inner, int fail_at_step) : inner_(inner), fail_at_step_(fail_at_step) {}
  PlantConstants nominal_constants() const override { return inner_.nominal_constants(); }
  double time_s() const override { return inner_.time_s(); }
  ArmMeasurement measure_arms() const override { return inner_.measure_arms(); }
  PlantStatus advance(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts) override {
    if (++steps_ == fail_at_step_) throw std::runtime_error("solver diverged");
    return inner_.advance(t_end_s, command, impacts);
  }
  std::string lost_reason() const override { return inner_.lost_reason(); }
  PlantSnapshot snapshot() const override { return inner_.snapshot(); }
  const std::vector<ImpactRecord>& impact_records() const override { return inner_.impact_records(); }

 private:
  Plant& inner_;
  int fail_at_step_;
  int steps_ = 0;
};

// A controller that throws at its first impact.
class ThrowsOnImpact : public Recorder {
 public:
  void on_impact(const ImpactEvent&) override { throw std::runtime_error("no estimate yet"); }
};

TEST(ClosedLoop, APlantThatThrowsIsAPlantFaultAndKeepsTheImpactsSoFar) {
  auto ball = dropped_ball();
  FailingPlant plant(ball, 2000);  // 2 s in: the ball has bounced by then
  Recorder controller;
  sensors::ImpactSensor sensor(sensors::ImpactSensorModel{}, 1);
  ClosedLoopOptions options;
  options.duration_s = 3.0;
  const ClosedLoopResult result = run_closed_loop(plant, controller, sensor, plant.nominal_constants(), options);
  EXPECT_EQ(result.outcome, RunOutcome::kPlantFault);
  EXPECT_STREQ(to_string(result.outcome), "plant-fault");
  EXPECT_EQ(result.reason, "the plant failed: solver diverged");
  EXPECT_FALSE(result.true_impacts.empty());
  EXPECT_NEAR(result.end_time_s, 1.999, 1e-9);
  EXPECT_TRUE(is_fault(result.outcome));
}

TEST(ClosedLoop, AControllerThatThrowsIsAControllerFaultNotThePlants) {
  auto plant = dropped_ball();
  ThrowsOnImpact controller;
  sensors::ImpactSensor sensor(sensors::ImpactSensorModel{}, 1);
  ClosedLoopOptions options;
  options.duration_s = 3.0;
  const ClosedLoopResult result = run_closed_loop(plant, controller, sensor, plant.nominal_constants(), options);
  EXPECT_EQ(result.outcome, RunOutcome::kControllerFault);
  EXPECT_EQ(result.reason, "the controller failed: no estimate yet");
  EXPECT_EQ(result.true_impacts.size(), 1u);
  EXPECT_FALSE(is_fault(RunOutcome::kLost));
}

// A sensor whose model fails once the plant has produced an impact.
class FailingSensor final : public sensors::Sensor {
 public:
  void observe(double, const std::vector<TrueImpact>& impacts) override {
    if (!impacts.empty()) throw std::runtime_error("detector saturated");
  }
  void collect(double, std::vector<sensors::Detection>&) override {}
};

TEST(ClosedLoop, ASensorThatThrowsIsASensorFaultAndTheImpactIsStillRecorded) {
  auto plant = dropped_ball();
  Recorder controller;
  FailingSensor sensor;
  ClosedLoopOptions options;
  options.duration_s = 3.0;
  const ClosedLoopResult result = run_closed_loop(plant, controller, sensor, plant.nominal_constants(), options);
  EXPECT_EQ(result.outcome, RunOutcome::kSensorFault);
  EXPECT_STREQ(to_string(result.outcome), "sensor-fault");
  EXPECT_EQ(result.reason, "the sensor failed: detector saturated");
  EXPECT_EQ(result.true_impacts.size(), 1u);
  EXPECT_TRUE(controller.events.empty());
}

}  // namespace
}  // namespace wiper::closed_loop
