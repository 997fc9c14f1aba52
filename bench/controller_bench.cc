// The cost of one on_tick of an external controller in this process and in
// the C plugin host (wiper-plugin-host, an exec'd process), where every call
// is a round trip of protocol frames over a socket: the
// figure behind controller.isolation's default (docs/performance.md). The
// plugin is tests/plugins/example_plugin.cc, whose own work (a sine and a
// cosine per arm) is small, so the difference is the isolation's price.
//
//   BM_PluginTick/in_process, /process    each alone
//   BM_ProcessOverInProcess               both interleaved in the same
//                                         iterations, so that a change of the
//                                         machine's load moves both: its
//                                         counters: in_process_us and
//                                         c_plugin_host_us per on_tick, and
//                                         `ratio` = c_plugin_host / in-process
//   BM_PythonTick                         the Python host (python_controller.h)
//                                         running the Python twin of the plugin
//   BM_PythonOverOthers                   in process, the C host and the Python
//                                         host interleaved: per-tick counters
//                                         and the Python host's ratios to both

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <memory>

#include "controllers/plugin_launch.h"
#include "controllers/python_controller.h"

namespace wiper::controllers {
namespace {

std::unique_ptr<Controller> example_plugin(PluginIsolation isolation) {
  PluginLaunch launch;
  launch.isolation = isolation;
  // The bench is not next to the program: it finds the C plugin host here.
  ::setenv("WIPER_PLUGIN_HOST", WIPER_PLUGIN_HOST_EXECUTABLE, 0);
  auto controller =
      load_plugin(WIPER_EXAMPLE_PLUGIN, {{"amplitude", "0.15"}, {"omega_radps", "3.4"}}, launch, PlantKind::kWiper);
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.arm_count = 2;
  controller->reset(constants, 0.0);
  return controller;
}

// One on_tick at the next 1 ms tick.
void tick(Controller& controller, ArmMeasurement& arms, long& count) {
  arms.t_s = 1e-3 * static_cast<double>(count++);
  benchmark::DoNotOptimize(controller.on_tick(arms));
}

void BM_PluginTick(benchmark::State& state, PluginIsolation isolation) {
  const auto controller = example_plugin(isolation);
  ArmMeasurement arms;
  arms.arm_count = 2;
  long count = 0;
  for (auto _ : state) tick(*controller, arms, count);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_PluginTick, in_process, PluginIsolation::kInProcess);
BENCHMARK_CAPTURE(BM_PluginTick, process, PluginIsolation::kProcess);

void BM_ProcessOverInProcess(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  constexpr int kTicks = 1000;  // per isolation and iteration
  const auto here = example_plugin(PluginIsolation::kInProcess);
  const auto there = example_plugin(PluginIsolation::kProcess);
  ArmMeasurement arms;
  arms.arm_count = 2;
  long here_count = 0, there_count = 0;
  double here_s = 0, there_s = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    for (int i = 0; i < kTicks; ++i) tick(*here, arms, here_count);
    const auto middle = Clock::now();
    for (int i = 0; i < kTicks; ++i) tick(*there, arms, there_count);
    here_s += std::chrono::duration<double>(middle - start).count();
    there_s += std::chrono::duration<double>(Clock::now() - middle).count();
  }
  const double ticks = static_cast<double>(state.iterations()) * kTicks;
  state.counters["in_process_us"] = 1e6 * here_s / ticks;
  state.counters["c_plugin_host_us"] = 1e6 * there_s / ticks;
  state.counters["ratio"] = there_s / here_s;
}
BENCHMARK(BM_ProcessOverInProcess);

// The Python host (controllers/python_controller.h) running the Python twin
// of the example plugin (tests/python/laws/example_law.py): the same sine per
// arm, so the difference is the interpreter's and its protocol's.
std::unique_ptr<Controller> example_law() {
  PluginHostOptions options;
  auto controller = load_python_controller(WIPER_EXAMPLE_LAW, "", {{"amplitude", "0.15"}, {"omega_radps", "3.4"}},
                                           options, PlantKind::kWiper);
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.arm_count = 2;
  controller->reset(constants, 0.0);
  return controller;
}

void BM_PythonTick(benchmark::State& state) {
  const auto controller = example_law();
  ArmMeasurement arms;
  arms.arm_count = 2;
  long count = 0;
  for (auto _ : state) tick(*controller, arms, count);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PythonTick);

// In process, the C plugin host and the Python host interleaved in the same
// iterations: counters per tick and the ratios python / in-process and
// python / C host.
void BM_PythonOverOthers(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  constexpr int kTicks = 1000;  // per controller and iteration
  const auto here = example_plugin(PluginIsolation::kInProcess);
  const auto c_host = example_plugin(PluginIsolation::kProcess);
  const auto python = example_law();
  Controller* controllers[] = {here.get(), c_host.get(), python.get()};
  ArmMeasurement arms;
  arms.arm_count = 2;
  long counts[3] = {0, 0, 0};
  double seconds[3] = {0, 0, 0};
  for (auto _ : state) {
    for (int k = 0; k < 3; ++k) {
      const auto start = Clock::now();
      for (int i = 0; i < kTicks; ++i) tick(*controllers[k], arms, counts[k]);
      seconds[k] += std::chrono::duration<double>(Clock::now() - start).count();
    }
  }
  const double ticks = static_cast<double>(state.iterations()) * kTicks;
  state.counters["in_process_us"] = 1e6 * seconds[0] / ticks;
  state.counters["c_host_us"] = 1e6 * seconds[1] / ticks;
  state.counters["python_us"] = 1e6 * seconds[2] / ticks;
  state.counters["python_over_in_process"] = seconds[2] / seconds[0];
  state.counters["python_over_c_host"] = seconds[2] / seconds[1];
}
BENCHMARK(BM_PythonOverOthers);

}  // namespace
}  // namespace wiper::controllers
