// Plugins that throw, return NaN, report a failure, block or crash. In
// process, the closed loop contains the first three (kControllerFault with
// the reason); a crash takes the whole program down and a block hangs it,
// which is why the plugin host (controllers/plugin_host.h) runs a plugin in a
// child process: there every one of the five ends the run with a clear
// status, the host program carries on, and no child process is left behind.
#include <sys/wait.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <string>

#include "controllers/plugin_controller.h"
#include "controllers/plugin_host.h"
#include "core/parameter_error.h"
#include "fault_harness.h"
#include "runner/scenario_run.h"

namespace wiper::faults {
namespace {

// A puck thrown between arms held at rest (the faulty plugin's command)
// falls onto the right arm after about 0.3 s: ticks, an impact, and resets
// all happen within the run's two seconds.
scenario::Scenario faulty_plugin_scenario(const std::string& fault, const std::string& during, int at) {
  return scenario_from(std::string("plant: {kind: wiper, backend: exact-planar, theta_deg: 40}\n")
                           .append("controller:\n  plugin: ")
                           .append(WIPER_FAULTY_PLUGIN)
                           .append("\n  parameters: {fault: ")
                           .append(fault)
                           .append(", during: ")
                           .append(during)
                           .append(", at: '")
                           .append(std::to_string(at))
                           .append("'}\ninitial: {throw: {position_m: [0.05, 0.45]}}\nstop: {duration_s: 2}\n"));
}

std::unique_ptr<controllers::Controller> in_process(const scenario::Scenario& s) {
  return controllers::load_plugin_controller(s.controller.plugin_path, s.controller.parameters, s.plant.kind);
}

std::unique_ptr<controllers::Controller> isolated(const scenario::Scenario& s, double timeout_s = 0.3) {
  controllers::PluginHostOptions options;
  options.call_timeout_s = timeout_s;
  options.load_timeout_s = 1.0;
  return controllers::load_isolated_plugin_controller(s.controller.plugin_path, s.controller.parameters, options,
                                                          s.plant.kind);
}

bool no_child_left() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

void expect_fault(const closed_loop::ClosedLoopResult& result, const std::string& reason_part) {
  EXPECT_EQ(result.outcome, closed_loop::RunOutcome::kControllerFault) << result.reason;
  EXPECT_NE(result.reason.find(reason_part), std::string::npos) << result.reason;
}

TEST(PluginFaultsInProcess, AWellBehavedFaultyPluginCompletes) {
  const auto s = faulty_plugin_scenario("none", "tick", 1);
  const auto result = run_loop(s, *in_process(s));
  EXPECT_NE(result.outcome, closed_loop::RunOutcome::kControllerFault) << result.reason;
  EXPECT_FALSE(result.true_impacts.empty());  // the scenario does reach an impact
}

TEST(PluginFaultsInProcess, ThrowNanAndFailureEndTheRunAsControllerFaults) {
  auto s = faulty_plugin_scenario("throw", "tick", 50);
  expect_fault(run_loop(s, *in_process(s)), "thrown as asked");
  s = faulty_plugin_scenario("throw", "impact", 1);
  expect_fault(run_loop(s, *in_process(s)), "thrown as asked");
  s = faulty_plugin_scenario("nan", "tick", 50);
  const auto nan = run_loop(s, *in_process(s));
  expect_fault(nan, "non-finite command");
  EXPECT_NEAR(nan.end_time_s, 0.049, 1e-9);  // stopped at the 50th tick, before the NaN reached the arms
  s = faulty_plugin_scenario("fail", "tick", 50);
  expect_fault(run_loop(s, *in_process(s)), "reported a failure");
}

// What the plugin host exists for: in process, a crashing plugin ends the program.
TEST(PluginFaultsInProcessDeathTest, ACrashEndsTheWholeProgram) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto s = faulty_plugin_scenario("crash", "tick", 5);
  EXPECT_DEATH(run_loop(s, *in_process(s)), "");
}

TEST(PluginFaultsIsolated, AWellBehavedPluginGivesTheSameRunAsInProcess) {
  const auto s = scenario_from(std::string("plant: {kind: wiper, backend: exact-planar, theta_deg: 40}\n")
                                   .append("controller: {plugin: ")
                                   .append(WIPER_EXAMPLE_PLUGIN)
                                   .append(", parameters: {amplitude: '0.15', omega_radps: '3.4'}}\n")
                                   .append("initial: {throw: {position_m: [0.05, 0.45]}}\nstop: {duration_s: 5}\n"));
  const auto here = run_loop(s, *in_process(s));
  const auto there = run_loop(s, *isolated(s, 5.0));
  ASSERT_FALSE(here.true_impacts.empty());
  EXPECT_EQ(here.outcome, there.outcome);
  ASSERT_EQ(here.true_impacts.size(), there.true_impacts.size());
  for (size_t i = 0; i < here.true_impacts.size(); ++i) EXPECT_EQ(here.true_impacts[i].t_s, there.true_impacts[i].t_s);
  EXPECT_TRUE(no_child_left());
}

TEST(PluginFaultsIsolated, EveryFaultEndsTheRunWithItsReason) {
  struct Case {
    const char* fault;
    const char* during;
    const char* reason;
  };
  const Case cases[] = {
      {"throw", "tick", "failed in on_tick: faulty plugin: thrown as asked"},
      {"throw", "reset", "failed in reset: faulty plugin: thrown as asked"},  // the loop's own reset
      {"nan", "tick", "non-finite command"},
      {"fail", "tick", "failed in on_tick"},
      {"crash", "tick", "died in on_tick: its process"},
      {"crash", "impact", "died in on_impact: its process"},
      {"crash", "reset", "died in reset: its process"},
      {"block", "tick", "did not answer on_tick within 0.3 s: its process was killed"},
      {"block", "impact", "did not answer on_impact within 0.3 s"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.fault) + " during " + c.during);
    // The plant builder resets the controller once before the loop does (for
    // its first command): the reset that faults is the loop's, the second.
    const std::string during = c.during;
    const auto s = faulty_plugin_scenario(c.fault, during, during == "tick" ? 50 : during == "reset" ? 2 : 1);
    const auto start = std::chrono::steady_clock::now();
    {
      // A crash gets a long call timeout, so that a sanitizer's slow report in
      // the child still reads as a crash; a block gets the short one.
      const auto controller = isolated(s, std::string(c.fault) == "crash" ? 30.0 : 0.3);
      expect_fault(run_loop(s, *controller), c.reason);
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
    EXPECT_TRUE(no_child_left());
  }
}

// The runner asks the controller for its first command before the closed loop
// (runner/plant_builder.h, first_command_for): a plugin that fails there is a
// ControllerStartFailure, which a scenario run reports as a controller fault.
TEST(PluginFaultsIsolated, AFaultAtTheFirstResetIsAControllerFault) {
  const auto crashing = faulty_plugin_scenario("crash", "reset", 1);
  EXPECT_THROW(runner::first_command_for(crashing, *isolated(crashing)), closed_loop::ControllerStartFailure);
  const auto thrown = faulty_plugin_scenario("throw", "reset", 1);
  const runner::ScenarioRun run = runner::run_scenario(thrown);
  EXPECT_EQ(run.verdict, "fault");
  EXPECT_EQ(run.result.outcome, closed_loop::RunOutcome::kControllerFault);
  EXPECT_NE(run.result.reason.find("thrown as asked"), std::string::npos) << run.result.reason;
}

TEST(PluginFaultsIsolated, ACrashNamesTheSignal) {
  const auto s = faulty_plugin_scenario("crash", "tick", 5);
  // A call timeout long enough for a sanitizer's report: under ASan and UBSan
  // the child spends longer than 0.3 s reporting the null store before it
  // aborts, and that must still read as a crash, not as a plugin that blocks.
  const auto result = run_loop(s, *isolated(s, 30.0));
  // Under AddressSanitizer the child reports the SEGV and aborts instead.
  EXPECT_TRUE(result.reason.find("killed by signal 11") != std::string::npos ||
              result.reason.find("killed by signal 6") != std::string::npos ||
              result.reason.find("exited with status") != std::string::npos)
      << result.reason;
}

TEST(PluginFaultsIsolated, FaultsWhileLoadingAreRefusalsLikeInProcess) {
  const auto refused = faulty_plugin_scenario("fail", "create", 1);
  std::string here, there;
  try {
    in_process(refused);
  } catch (const ParameterError& error) {
    here = error.what();
  }
  try {
    isolated(refused);
  } catch (const ParameterError& error) {
    there = error.what();
  }
  EXPECT_NE(here.find("refused as asked"), std::string::npos) << here;
  EXPECT_EQ(here, there);
  const auto wrong = scenario_from(std::string("plant: {kind: wiper, backend: exact-planar}\ncontroller: {plugin: ")
                                       .append(WIPER_WRONG_VERSION_PLUGIN)
                                       .append("}\ninitial: {throw: {position_m: [0.05, 0.45]}}\nstop: {duration_s: 1}\n"));
  EXPECT_THROW(isolated(wrong), ParameterError);
  for (const char* fault : {"crash", "block", "throw"}) {
    SCOPED_TRACE(fault);
    const auto s = faulty_plugin_scenario(fault, "create", 1);
    try {
      isolated(s);
      ADD_FAILURE() << "loaded";
    } catch (const ParameterError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find("controller.plugin"), std::string::npos) << what;
    }
  }
  EXPECT_TRUE(no_child_left());
}

TEST(PluginFaultsIsolated, OptionsAreChecked) {
  controllers::PluginHostOptions options;
  options.call_timeout_s = 0;
  EXPECT_THROW(options.validate(), ParameterError);
  options.call_timeout_s = 1;
  options.load_timeout_s = std::nan("");
  EXPECT_THROW(options.validate(), ParameterError);
}

}  // namespace
}  // namespace wiper::faults
