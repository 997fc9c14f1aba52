// The commanded motion replays each tick's quadratic, and the recording plant
// logs exactly what the plant is told.
#include "analysis/compare/commanded_motion.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace wiper::compare {
namespace {

ArmCommand command(double position, double velocity, double acceleration) {
  ArmCommand c;
  c.arms[0] = {position, velocity, acceleration};
  c.arms[1] = {-position, -velocity, -acceleration};
  return c;
}

TEST(CommandedMotion, FollowsTheQuadraticOfTheTickInForce) {
  CommandLog log;
  log.add(0.0, command(0.1, 1.0, -2.0));
  log.add(0.001, command(0.2, 0.5, 4.0));
  const CommandedMotion right(log, 0, 0.001), left(log, 1, 0.001);
  const analytic::MotionSample a = right.at(0.0005);
  EXPECT_DOUBLE_EQ(a.position, 0.1 + 1.0 * 0.0005 - 2.0 * 0.0005 * 0.0005 / 2);
  EXPECT_DOUBLE_EQ(a.velocity, 1.0 - 2.0 * 0.0005);
  EXPECT_DOUBLE_EQ(a.acceleration, -2.0);
  EXPECT_DOUBLE_EQ(right.at(0.001).position, 0.2);  // a tick starts its own quadratic
  EXPECT_DOUBLE_EQ(right.at(0.003).position, 0.2 + 0.5 * 0.002 + 4.0 * 0.002 * 0.002 / 2);  // the last goes on
  EXPECT_DOUBLE_EQ(left.at(0.0005).position, -a.position);
  EXPECT_EQ(log.tick_at(-1.0), 0u);
  EXPECT_EQ(log.tick_at(0.0015), 1u);
}

TEST(CommandedMotion, TicksMustIncrease) {
  CommandLog log;
  log.add(0.0, command(0, 0, 0));
  EXPECT_THROW(log.add(0.0, command(0, 0, 0)), std::logic_error);
  EXPECT_THROW(CommandedMotion(CommandLog{}, 0, 0.001), std::logic_error);
}

class StubPlant final : public Plant {
 public:
  PlantConstants nominal_constants() const override { return {}; }
  double time_s() const override { return t_; }
  ArmMeasurement measure_arms() const override { return {}; }
  PlantStatus advance(double t_end_s, const ArmCommand&, std::vector<TrueImpact>&) override {
    t_ = t_end_s;
    return PlantStatus::kRunning;
  }
  std::string lost_reason() const override { return {}; }
  PlantSnapshot snapshot() const override { return {}; }
  const std::vector<ImpactRecord>& impact_records() const override { return records_; }

 private:
  double t_ = 0.5;
  std::vector<ImpactRecord> records_;
};

TEST(CommandRecordingPlant, LogsEachCommandAtTheTimeItIsGiven) {
  StubPlant stub;
  CommandLog log;
  CommandRecordingPlant plant(stub, log);
  std::vector<TrueImpact> impacts;
  plant.advance(0.501, command(1, 2, 3), impacts);
  plant.advance(0.502, command(4, 5, 6), impacts);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_DOUBLE_EQ(log.start_of(0), 0.5);
  EXPECT_DOUBLE_EQ(log.start_of(1), 0.501);
  EXPECT_DOUBLE_EQ(log.command(1).arms[0].velocity, 5.0);
  EXPECT_DOUBLE_EQ(plant.time_s(), 0.502);
}

}  // namespace
}  // namespace wiper::compare
