// `wiper run` with a Python controller (controller.python): the example law
// gives the same impacts as its built-in twin, and each kind of bad law is a
// refusal before the run or a controller fault naming the file, the line and
// the method, with everything recorded so far kept.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../csv_columns.h"
#include "run_directory_reading.h"
#include "run_wiper.h"

namespace wiper::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr int kExitControllerFault = 1;  // cli/exit_codes.h's kExitFailure
constexpr int kExitRefused = 2;

std::string law(const std::string& name) { return std::string(WIPER_SOURCE_DIR) + "/tests/python/laws/" + name; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Runs examples/python/<law>.yaml and its built-in twin <law>_builtin.yaml and
// expects the same `count` true impacts, on the same arms, at times within
// 1e-12 s: the Python law's arithmetic is the built-in's, in the same order.
void expect_twin_impacts(const fs::path& dir, const std::string& law, std::size_t count) {
  const std::string examples = std::string(WIPER_SOURCE_DIR) + "/examples/python/";
  const std::string twin = law + "_builtin";
  for (const std::string& name : {law, twin}) {
    const CommandResult result =
        run_wiper("run " + examples + name + ".yaml --out " + (dir / name).string());
    ASSERT_EQ(result.exit_code, 0) << name << ": " << result.out << result.err;
  }
  const auto python = true_impacts(dir / law);
  const auto builtin = true_impacts(dir / twin);
  ASSERT_EQ(python.size(), count);
  ASSERT_EQ(builtin.size(), python.size());
  double largest = 0;
  for (std::size_t k = 0; k < python.size(); ++k) {
    EXPECT_EQ(python[k].arm, builtin[k].arm) << "impact " << k;
    largest = std::max(largest, std::abs(python[k].t_s - builtin[k].t_s));
  }
  EXPECT_LE(largest, 1e-12) << "the largest difference of the impact times, s";
  const std::string resolved = read_text(dir / law / "scenario.yaml");
  EXPECT_TRUE(contains(resolved, "python: \"" + examples + law + ".py\"")) << resolved;
}

TEST(WiperRunPython, TheExampleLawGivesTheImpactsOfItsBuiltInTwin) {
  const auto dir = fresh_directory("python-twin");
  expect_twin_impacts(dir, "period_one_sinusoid", 200);
  fs::remove_all(dir);
}

// A feedback law: deadbeat.py reads the measured impacts (on_impact) through a
// sensor that is late, misses impacts and makes spurious ones, and still gives
// the built-in deadbeat's impacts.
TEST(WiperRunPython, TheExampleFeedbackLawGivesTheImpactsOfItsBuiltInTwin) {
  const auto dir = fresh_directory("python-feedback-twin");
  expect_twin_impacts(dir, "deadbeat", 200);
  fs::remove_all(dir);
}

// The wiper plant with pivots together, the puck thrown between arms that
// faulty_law.py holds at rest: three impacts before the 1000th tick.
fs::path python_scenario(const fs::path& dir, const std::string& controller) {
  fs::create_directories(dir);
  const auto file = dir / "scenario-in.yaml";
  std::ofstream(file) << "name: faulty-python\n"
                      << "plant: {kind: wiper, backend: exact-planar, theta_deg: 40, pivot_separation_m: 0}\n"
                      << "controller:\n"
                      << controller
                      << "initial: {throw: {position_m: [0.05, 0.45]}}\n"
                      << "stop: {duration_s: 2}\n"
                      << "output: {write: [impacts, detections, summary, trajectory]}\n";
  return file;
}

struct PythonRun {
  CommandResult result;
  json summary;
};

PythonRun run_python(const fs::path& dir, const std::string& controller) {
  const auto file = python_scenario(dir, controller);
  PythonRun run;
  run.result = run_wiper("run " + file.string() + " --out " + (dir / "out").string());
  if (fs::exists(dir / "out" / "summary.json")) run.summary = json::parse(read_text(dir / "out" / "summary.json"));
  return run;
}

std::string faulty(const std::string& fault, const std::string& at, const std::string& more = "") {
  return "  python: " + law("faulty_law.py") + "\n" + more + "  parameters: {fault: " + fault + ", at: " + at + "}\n";
}

// A controller fault keeps the resolved scenario, the impacts up to the fault
// and, once the loop has run, the trajectory and the recording; its reason
// names the law's file, line and method. (A reset that fails ends the run
// before its first tick: nothing has been sampled.)
void expect_fault_kept(const fs::path& out, const PythonRun& run, const std::string& reason, std::size_t impacts) {
  EXPECT_EQ(run.result.exit_code, kExitControllerFault) << run.result.out << run.result.err;
  EXPECT_EQ(run.summary["loop_outcome"], "controller-fault");
  const std::string summary_reason = run.summary["reason"].get<std::string>();
  EXPECT_TRUE(contains(summary_reason, reason)) << summary_reason;
  EXPECT_TRUE(contains(run.result.out, reason)) << run.result.out;
  EXPECT_EQ(true_impacts(out).size(), impacts);
  EXPECT_EQ(run.summary["true_impacts"].get<std::size_t>(), impacts);
  for (const char* file : {"scenario.yaml", "impacts.csv", "summary.json"}) EXPECT_TRUE(fs::exists(out / file)) << file;
  if (impacts > 0) {  // the loop ran: its samples too
    for (const char* file : {"trajectory.csv", "recording.json"}) EXPECT_TRUE(fs::exists(out / file)) << file;
  }
}

TEST(WiperRunPython, AnExceptionInOnImpactIsAControllerFaultNamingTheLine) {
  const auto dir = fresh_directory("python-raise");
  const PythonRun run = run_python(dir, faulty("1", "2"));
  expect_fault_kept(dir / "out", run,
                    law("faulty_law.py") + ":35 in on_impact: ValueError: impact 2 at t = ", 2);
  fs::remove_all(dir);
}

TEST(WiperRunPython, ABlockingCallIsAControllerFaultSayingWhereItWas) {
  const auto dir = fresh_directory("python-block");
  const PythonRun run = run_python(dir, faulty("2", "1000", "  call_timeout_s: 0.2\n"));
  expect_fault_kept(dir / "out", run, "did not answer on_tick within 0.2 s", 3);
  const std::string reason = run.summary["reason"].get<std::string>();
  EXPECT_TRUE(contains(reason, law("faulty_law.py") + ":4")) << reason;  // lines 40-41: the loop
  EXPECT_TRUE(contains(reason, " in on_tick: did not return in time: interrupted here")) << reason;
  EXPECT_NEAR(run.summary["end_time_s"].get<double>(), 0.999, 1e-9);  // the 1000th tick
  fs::remove_all(dir);
}

TEST(WiperRunPython, AWrongReturnTypeIsAControllerFaultNamingTheMethod) {
  const auto dir = fresh_directory("python-wrong-type");
  const PythonRun run = run_python(dir, faulty("3", "1000"));
  expect_fault_kept(dir / "out", run,
                    law("faulty_law.py") + ":37 in on_tick: it returned a str ('at rest'), not a "
                                           "wiper_control.Command",
                    3);
  fs::remove_all(dir);
}

TEST(WiperRunPython, AHostThatEndsItselfIsAControllerFaultNamingItsExitStatus) {
  const auto dir = fresh_directory("python-exit");
  const PythonRun run = run_python(dir, faulty("5", "1000"));
  expect_fault_kept(dir / "out", run, "died in on_tick: its process exited with status 3", 3);
  fs::remove_all(dir);
}

// Python code stuck inside a C call does not run the SIGUSR1 handler: the
// host is killed after its grace and the fault has no line to quote.
TEST(WiperRunPython, ACallBlockedInCCodeIsKilledAfterTheGrace) {
  const auto dir = fresh_directory("python-block-in-c");
  const PythonRun run = run_python(dir, faulty("6", "1000", "  call_timeout_s: 0.2\n"));
  expect_fault_kept(dir / "out", run, "did not answer on_tick within 0.2 s: its process was killed", 3);
  EXPECT_FALSE(contains(run.summary["reason"].get<std::string>(), "it said")) << run.summary["reason"];
  fs::remove_all(dir);
}

// A refusal before the run: exit 2, the scenario's location, nothing written.
void expect_refused(const fs::path& dir, const PythonRun& run, const std::string& where, const std::string& message) {
  EXPECT_EQ(run.result.exit_code, kExitRefused) << run.result.out << run.result.err;
  EXPECT_TRUE(contains(run.result.err, (dir / "scenario-in.yaml").string() + ":" + where)) << run.result.err;
  EXPECT_TRUE(contains(run.result.err, message)) << run.result.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(WiperRunPython, AnExceptionInInitIsRefusedBeforeTheRun) {
  const auto dir = fresh_directory("python-init");
  const PythonRun run = run_python(dir, faulty("7", "1"));
  expect_refused(dir, run, "4:11: controller.python: ",
                 law("faulty_law.py") + ":25 in __init__: KeyError: 'no such law'");
  fs::remove_all(dir);
}

TEST(WiperRunPython, AFileThatDoesNotParseIsRefusedNamingItsLine) {
  const auto dir = fresh_directory("python-syntax");
  const PythonRun run = run_python(dir, "  python: " + law("does_not_parse.py") + "\n");
  expect_refused(dir, run, "4:11: controller.python: " + law("does_not_parse.py") +
                                ":5:28: SyntaxError: expected ':' (the file does not parse)",
                 "expected a Python controller that loads");
  fs::remove_all(dir);
}

TEST(WiperRunPython, AClassWithoutOnTickIsRefusedNamingTheClassAndTheMethod) {
  const auto dir = fresh_directory("python-no-tick");
  const PythonRun run = run_python(dir, "  python: " + law("no_on_tick.py") + "\n");
  expect_refused(dir, run, "4:11: controller.python: " + law("no_on_tick.py") +
                                ":4 in class Forgetful: no method on_tick",
                 "expected a Python controller that loads");
  fs::remove_all(dir);
}

TEST(WiperRunPython, AParameterOutOfItsDeclaredRangeIsRefusedAsABuiltInsIs) {
  const auto dir = fresh_directory("python-range");
  const PythonRun run = run_python(dir, "  python: " + law("faulty_law.py") + "\n  parameters: {fault: 9}\n");
  // As a built-in's: at the value, the declared range.
  expect_refused(dir, run, "5:23: controller.parameters.fault: 9 is out of range; expected a number in [0, 7]", "");
  fs::remove_all(dir);
}

TEST(WiperRunPython, AnUnknownParameterIsRefusedWithTheNearestDeclaredOne) {
  const auto dir = fresh_directory("python-unknown");
  const PythonRun run = run_python(dir, "  python: " + law("faulty_law.py") + "\n  parameters: {fualt: 1}\n");
  expect_refused(dir, run, "5:16: controller.parameters.fualt: unknown key", "did you mean fault?");
  fs::remove_all(dir);
}

TEST(WiperRunPython, AnExceptionInResetIsAControllerFaultNamingTheMethod) {
  const auto dir = fresh_directory("python-reset");
  const PythonRun run = run_python(dir, faulty("4", "1"));
  expect_fault_kept(dir / "out", run, law("faulty_law.py") + ":30 in reset: RuntimeError: reset refuses to start", 0);
  fs::remove_all(dir);
}

TEST(WiperRunPython, InProcessIsRefused) {
  const auto dir = fresh_directory("python-in-process");
  const PythonRun run = run_python(dir, "  python: " + law("good_law.py") + "\n  isolation: in-process\n");
  expect_refused(dir, run, "5:14: controller.isolation: ", "a Python controller cannot run in-process");
  fs::remove_all(dir);
}

TEST(WiperRunPython, TheClassIsNamedWhenTheFileHoldsSeveral) {
  const auto dir = fresh_directory("python-class");
  const PythonRun several = run_python(dir, "  python: " + law("two_classes.py") + "\n");
  expect_refused(dir, several,
                 "4:11: controller.python: " + law("two_classes.py") +
                     ": several controller classes: Left (line 4), Right (line 9); name one with controller.class",
                 "expected a Python controller that loads");
  const PythonRun named = run_python(dir, "  python: " + law("two_classes.py") + "\n  class: Right\n");
  EXPECT_EQ(named.result.exit_code, 0) << named.result.out << named.result.err;
  EXPECT_TRUE(contains(read_text(dir / "out" / "scenario.yaml"), "class: Right"));
  fs::remove_all(dir);
}

TEST(WiperControlList, ListsAPythonControllersDeclaredParameters) {
  const std::string file = std::string(WIPER_SOURCE_DIR) + "/examples/python/period_one_sinusoid.py";
  const CommandResult result = run_wiper("control list --json --python " + file);
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const json list = json::parse(result.out);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["name"], "PeriodOneSinusoid");
  EXPECT_EQ(list[0]["plants"], json::array({"wiper"}));
  ASSERT_EQ(list[0]["parameters"].size(), 4u);
  EXPECT_EQ(list[0]["parameters"][0]["name"], "amplitude_deg");
  EXPECT_EQ(list[0]["parameters"][0]["max"], 45.0);
  const CommandResult several = run_wiper("control list --python " + law("two_classes.py"));
  EXPECT_EQ(several.exit_code, 2);
  EXPECT_TRUE(contains(several.err, "several controller classes")) << several.err;
  const CommandResult named = run_wiper("control list --python " + law("two_classes.py") + " --class Right");
  EXPECT_EQ(named.exit_code, 0) << named.err;
  EXPECT_TRUE(contains(named.out, "Right (ball, square-wedge, wiper): Python controller")) << named.out;
}

// `wiper compare` runs the physics plant under the Python controller and
// predicts each impact with the analytic models, as for a plugin (no orbit:
// the controller is not the built-in sinusoid).
TEST(WiperComparePython, ComparesThePhysicsPlantUnderAPythonController) {
  const auto dir = fresh_directory("python-compare");
  fs::create_directories(dir);
  const auto file = dir / "compare.yaml";
  std::ofstream(file) << "plant: {kind: wiper, backend: physics, theta_deg: 40, incline_deg: 15, restitution: 0.5, "
                         "pivot_separation_m: 0}\n"
                      << "controller:\n  python: " << WIPER_SOURCE_DIR << "/examples/python/period_one_sinusoid.py\n"
                      << "  parameters: {amplitude_deg: 12, omega_radps: 8.1468}\n"
                      << "initial: {throw: {position_m: [0.05, 0.45]}}\nstop: {impacts: 5}\n";
  const CommandResult result =
      run_wiper("compare " + file.string() + " --out " + (dir / "out").string() + " --no-report --no-figures");
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_TRUE(contains(result.out, "exact planar  all")) << result.out;
  EXPECT_TRUE(contains(result.out, "the controller is not the open-loop sinusoid")) << result.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "scenario.yaml"));
  fs::remove_all(dir);
}

// A sweep's cells are scenarios like any other: the Python controller is
// found from the base file's folder and run in each cell, and the cells
// agree with the built-in twin's.
TEST(WiperRunPython, ASweepRunsThePythonControllerInEachCell) {
  const auto dir = fresh_directory("python-sweep");
  fs::create_directories(dir);
  const std::string examples = std::string(WIPER_SOURCE_DIR) + "/examples/python/";
  for (const char* name : {"period_one_sinusoid", "period_one_sinusoid_builtin"}) {
    const auto sweep = dir / (std::string(name) + "-sweep.yaml");
    std::ofstream(sweep) << "base: " << examples << name << ".yaml\n"
                         << "grid: {controller.parameters.amplitude_deg: [11, 13]}\n"
                         << "set: {stop.impacts: 20}\n";
    const CommandResult result = run_wiper("sweep " + sweep.string() + " --out " + (dir / name).string() + " --no-plot");
    ASSERT_EQ(result.exit_code, 0) << name << ": " << result.out << result.err;
    EXPECT_TRUE(contains(result.out, "2 cells; 0 already finished, ran 2")) << result.out;
  }
  // Each cell's hash is its scenario's, which names its controller: the
  // outcomes and the impacts must agree, not the hashes.
  const CsvColumns python(read_text(dir / "period_one_sinusoid" / "sweep.csv"));
  const CsvColumns builtin(read_text(dir / "period_one_sinusoid_builtin" / "sweep.csv"));
  ASSERT_EQ(python.size(), 2u);
  ASSERT_EQ(builtin.size(), python.size());
  for (std::size_t row = 0; row < python.size(); ++row) {
    EXPECT_EQ(python.text(row, "verdict"), "stabilised") << row;
    for (const char* column : {"outcome", "verdict", "true_impacts", "end_time_s", "flight_mean_s", "flight_std_s"})
      EXPECT_EQ(python.text(row, column), builtin.text(row, column)) << row << " " << column;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wiper::test
