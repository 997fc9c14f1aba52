// A scenario with `sensor.kind: accelerometer` end to end: the Wiper physics
// plant seen through its step tap, the sensor fed the arms' motion
// (runner/sensed_plant.h). With the open-loop sinusoid, which ignores the
// detections, the tap must leave the simulation bit for bit as it is with the
// contact sensor, and the accelerometer must hear every impact once, one to
// two physics steps late; the summary's counts are the detections' record.
#include <gtest/gtest.h>

#include <cmath>

#include "runner/run_directory.h"
#include "runner/scenario_run.h"
#include "scenario/loader.h"

namespace wiper::runner {
namespace {

const std::string kScenarios = WIPER_SCENARIO_DIR;

ScenarioRun run(std::vector<std::string> overrides) {
  scenario::LoadOptions load;
  load.overrides = std::move(overrides);
  load.overrides.push_back("stop.impacts=30");
  const scenario::Scenario s = scenario::load_scenario(kScenarios + "/wiper_period_one_physics.yaml", load);
  ScenarioRunOptions options;
  options.record_frames = false;
  return run_scenario(s, options);
}

TEST(AccelerometerRun, TheTapLeavesThePhysicsAsItIsAndHearsEveryImpact) {
  const ScenarioRun contact = run({});
  const ScenarioRun heard = run({"sensor.kind=accelerometer"});
  ASSERT_EQ(contact.result.outcome, closed_loop::RunOutcome::kCompleted) << contact.result.reason;
  ASSERT_EQ(heard.result.outcome, closed_loop::RunOutcome::kCompleted) << heard.result.reason;
  ASSERT_EQ(contact.result.true_impacts.size(), heard.result.true_impacts.size());
  for (std::size_t k = 0; k < contact.result.true_impacts.size(); ++k) {
    EXPECT_EQ(contact.result.true_impacts[k].t_s, heard.result.true_impacts[k].t_s) << k;
    EXPECT_EQ(contact.result.true_impacts[k].contact_position, heard.result.true_impacts[k].contact_position) << k;
  }
  EXPECT_EQ(contact.impact_records.size(), heard.impact_records.size());  // the plant's own records

  // Every impact but the last (which ends the run) heard once, 1 to 2 ms late.
  const auto& truth = heard.result.true_impacts;
  ASSERT_EQ(heard.result.measured_impacts.size(), truth.size() - 1);
  for (std::size_t j = 0; j < heard.result.measured_impacts.size(); ++j) {
    ASSERT_EQ(heard.result.measured_reports[j], static_cast<int>(j));
    const double delay = heard.result.measured_impacts[j].t_s - truth[j].t_s;
    EXPECT_GE(delay, 0.0) << j;
    EXPECT_LE(delay, 2e-3 + 1e-9) << j;
    EXPECT_EQ(heard.result.measured_impacts[j].arm, truth[j].arm) << j;
  }
  const auto summary = summary_json(heard);
  EXPECT_EQ(summary["false_detections"], 0);
  EXPECT_EQ(summary["missed_impacts"], 1);  // the last
}

TEST(AccelerometerRun, ItsMissesComeFromItsSeed) {
  const ScenarioRun a = run({"sensor.kind=accelerometer", "sensor.miss_probability=0.3", "sensor.seed=4"});
  const ScenarioRun b = run({"sensor.kind=accelerometer", "sensor.miss_probability=0.3", "sensor.seed=4"});
  const ScenarioRun c = run({"sensor.kind=accelerometer", "sensor.miss_probability=0.3", "sensor.seed=5"});
  ASSERT_EQ(a.result.measured_impacts.size(), b.result.measured_impacts.size());
  for (std::size_t j = 0; j < a.result.measured_impacts.size(); ++j)
    EXPECT_EQ(a.result.measured_impacts[j].t_s, b.result.measured_impacts[j].t_s);
  EXPECT_LT(a.result.measured_impacts.size(), a.result.true_impacts.size() - 1);
  EXPECT_NE(a.result.measured_reports, c.result.measured_reports);
}

}  // namespace
}  // namespace wiper::runner
