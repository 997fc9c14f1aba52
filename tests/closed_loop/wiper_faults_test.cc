// Faulty impact detections on the rotational map: wiper_feedback and
// wiper_mirror juggle 1,000 impacts with 5 % missed and 5 % false detections
// without a crash, a controller fault or a non-finite command; and hand-made
// faults (a missed, a false, a late detection) are absorbed as documented in
// wiper_synchroniser.h: bridged, rejected, bridged.
#include <gtest/gtest.h>

#include "../analytic/wedge_test_models.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analytic/plants.h"
#include "analytic/wedge_orbits.h"
#include "controllers/registry.h"
#include "controllers/wiper_blind_controller.h"
#include "core/units.h"
#include "closed_loop/closed_loop.h"

namespace wiper::closed_loop {
namespace {

constexpr double kOmega = 1.1 * kPi, kHalfPeriod = kPi / kOmega;

// Chapter 7's experiment: theta = 40 deg, e = 0.7, the table tilted 15 deg.
analytic::WedgeModel chapter7_model() { return analytic::test::wiper_wedge(40.0, 0.7); }

// The puck on the period-one orbit of (6.62) at A = 9 deg.
analytic::WiperMapPlant plant_on_orbit() {
  analytic::WiperMapPlantConfig config;
  config.model = chapter7_model();
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      config.model, analytic::Actuation::kRotational, {1, 1}, deg_to_rad(9.0), kOmega);
  config.start = analytic::orbit_state_right(orbit);
  return analytic::WiperMapPlant(config);
}

std::unique_ptr<controllers::Controller> create(const std::string& name,
                                                const controllers::ReferenceSchedule& reference) {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  controllers::ControllerSpec spec;
  spec.name = name;
  spec.reference = reference;
  return registry.create(spec, PlantKind::kWiper);
}

controllers::ReferenceSchedule period_one() {
  return controllers::ReferenceSchedule({{1, 0.0, 0.0, {kHalfPeriod}}});
}

struct Case {
  std::string name;
  controllers::ReferenceSchedule reference;
};

TEST(WiperFaults, ThousandImpactsWithFivePercentMissedAndFalseDetections) {
  const std::vector<Case> cases = {{"wiper_feedback", controllers::ReferenceSchedule::figure_7_1(kHalfPeriod)},
                                   {"wiper_feedback", period_one()},
                                   {"wiper_mirror", period_one()}};
  for (const Case& c : cases) {
    int lost = 0, runs = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      analytic::WiperMapPlant plant = plant_on_orbit();
      const auto controller = create(c.name, c.reference);
      sensors::ImpactSensorModel model;
      model.miss_probability = 0.05;
      model.false_rate_hz = 0.05 / 0.91;
      model.seed = seed;
      sensors::ImpactSensor sensor(model, 2);
      ClosedLoopOptions options;
      options.duration_s = 2000.0;
      options.max_impacts = 1000;
      PlantConstants constants = plant.nominal_constants();
      const ClosedLoopResult result = run_closed_loop(plant, *controller, sensor, constants, options);
      const auto& wiper = dynamic_cast<const controllers::WiperBlindController&>(*controller);
      const controllers::WiperSyncStats& s = wiper.sync_stats();
      std::printf("[measured] %s (%zu segments) seed %d: %s after %zu impacts%s%s; detections %d, "
                  "rejected %d, bridged %d, revised %d, start-ups %d, resyncs %d, fallbacks %d, clamped %d\n",
                  c.name.c_str(), c.reference.segments().size(), static_cast<int>(seed),
                  to_string(result.outcome), result.true_impacts.size(),
                  result.reason.empty() ? "" : ": ", result.reason.c_str(), s.detections, s.rejected,
                  s.coasted, s.revised, s.starts, s.resyncs, wiper.fallbacks(), result.clamped_commands);
      EXPECT_NE(result.outcome, RunOutcome::kControllerFault) << result.reason;
      ++runs;
      if (result.outcome == RunOutcome::kLost) ++lost;
      else EXPECT_EQ(result.true_impacts.size(), 1000u);
    }
    std::printf("[measured] %s: lost the puck in %d of %d runs\n", c.name.c_str(), lost, runs);
    EXPECT_EQ(lost, 0);
  }
}

// A scripted sensor: each true impact k (from 1) becomes the detections that
// `script` returns (none: missed); detections reach the controller at the
// first tick at or after their time, as through run_closed_loop.
using Script = std::function<std::vector<ImpactEvent>(int k, const TrueImpact& impact)>;

struct ScriptedRun {
  std::vector<TrueImpact> impacts;
  controllers::WiperSyncStats stats;
  int fallbacks = 0;
  bool finite = true;
};

ScriptedRun run_scripted(const std::string& name, int impacts, const Script& script) {
  analytic::WiperMapPlant plant = plant_on_orbit();
  const auto controller = create(name, period_one());
  const PlantConstants constants = plant.nominal_constants();
  controller->reset(constants, plant.time_s());
  ScriptedRun run;
  std::vector<ImpactEvent> pending;
  std::vector<TrueImpact> fresh;
  for (long tick = 0; static_cast<int>(run.impacts.size()) < impacts; ++tick) {
    const double t = plant.time_s();
    std::sort(pending.begin(), pending.end(),
              [](const ImpactEvent& a, const ImpactEvent& b) { return a.t_s < b.t_s; });
    while (!pending.empty() && pending.front().t_s <= t) {
      controller->on_impact(pending.front());
      pending.erase(pending.begin());
    }
    const ArmCommand command = controller->on_tick(plant.measure_arms());
    run.finite = run.finite && is_finite(command, 2);
    fresh.clear();
    if (plant.advance(t + constants.tick_s, command, fresh) != PlantStatus::kRunning) break;
    for (const TrueImpact& impact : fresh) {
      run.impacts.push_back(impact);
      for (const ImpactEvent& event : script(static_cast<int>(run.impacts.size()), impact))
        pending.push_back(event);
    }
  }
  const auto& wiper = dynamic_cast<const controllers::WiperBlindController&>(*controller);
  run.stats = wiper.sync_stats();
  run.fallbacks = wiper.fallbacks();
  return run;
}

// The largest difference of the impact times between two runs.
double time_difference(const ScriptedRun& a, const ScriptedRun& b) {
  double worst = 0;
  for (size_t i = 0; i < a.impacts.size() && i < b.impacts.size(); ++i)
    worst = std::max(worst, std::abs(a.impacts[i].t_s - b.impacts[i].t_s));
  return worst;
}

ImpactEvent detection(const TrueImpact& impact, double delay_s = 0.0, int arm = -1) {
  return {impact.t_s + delay_s, arm < 0 ? impact.arm : arm};
}

TEST(WiperFaults, HandMadeFaultsAreBridgedRejectedOrRevised) {
  struct Fault {
    const char* label;
    Script script;
    int coasted, rejected, revised;
  };
  const std::vector<Fault> faults = {
      {"missed detection of impact 30",
       [](int k, const TrueImpact& i) { return k == 30 ? std::vector<ImpactEvent>{} : std::vector{detection(i)}; },
       1, 0, 0},
      {"false detections mid-flight, on either arm",
       [](int k, const TrueImpact& i) {
         std::vector<ImpactEvent> d{detection(i)};
         if (k == 30) d.insert(d.end(), {detection(i, 0.45, 0), detection(i, 0.5, 1)});
         return d;
       },
       0, 2, 0},
      {"a false detection 25 ms before impact 30, on its arm",
       [](int k, const TrueImpact& i) {
         std::vector<ImpactEvent> d{detection(i)};
         if (k == 30) d.insert(d.begin(), detection(i, -0.025));
         return d;
       },
       0, 0, 1},
      {"impact 30 detected 60 ms late",
       [](int k, const TrueImpact& i) { return std::vector{detection(i, k == 30 ? 0.06 : 0.0)}; },
       1, 1, 0},
  };
  for (const char* name : {"wiper_feedback", "wiper_mirror"}) {
    const ScriptedRun clean =
        run_scripted(name, 60, [](int, const TrueImpact& i) { return std::vector{detection(i)}; });
    for (const Fault& fault : faults) {
      const ScriptedRun run = run_scripted(name, 60, fault.script);
      const double deviation = time_difference(run, clean);
      std::printf("[measured] %s, %s: bridged %d, rejected %d, revised %d, fallbacks %d; impact "
                  "times differ from the fault-free run by at most %.2e s\n", name, fault.label, run.stats.coasted,
                  run.stats.rejected, run.stats.revised, run.fallbacks, deviation);
      ASSERT_EQ(run.impacts.size(), 60u) << name << ": " << fault.label;
      EXPECT_TRUE(run.finite);
      EXPECT_EQ(run.stats.coasted, fault.coasted) << name << ": " << fault.label;
      EXPECT_EQ(run.stats.rejected, fault.rejected) << name << ": " << fault.label;
      EXPECT_EQ(run.stats.revised, fault.revised) << name << ": " << fault.label;
      EXPECT_EQ(run.fallbacks, 0);
      // Nothing changes for the puck: the observer bridges exactly, and the arm
      // that was to be hit keeps its law until the detection is final.
      EXPECT_LT(deviation, 1e-9) << name << ": " << fault.label;
    }
  }
}

}  // namespace
}  // namespace wiper::closed_loop
