// Closed-loop survival against the missed-impact rate (docs/reliability.md):
// one scenario file, run for every miss probability and seed, each run until
// it loses the puck or reaches --impacts. Survival is the number of true
// impacts before the loss (a run that completes is censored at --impacts).
//
//   faults_survival SCENARIO --label NAME [--set key=value ...]
//       [--rates 0,0.01,...] [--seeds 50] [--impacts 2000]
//
// Prints one CSV row per run: label,miss_probability,seed,outcome,impacts.
// scripts/survival.sh runs it for the figure.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/parameter_error.h"
#include "fault_harness.h"

namespace {

struct Request {
  std::string scenario_file, label = "run";
  std::vector<std::string> overrides;
  std::vector<double> rates = {0, 0.01, 0.02, 0.03, 0.05, 0.07, 0.10};
  int seeds = 50;
  long long impacts = 2000;
};

std::vector<double> numbers(const std::string& list) {
  std::vector<double> values;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');) values.push_back(std::stod(item));
  return values;
}

Request parse(int argc, char** argv) {
  Request request;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--set" && has_value) request.overrides.push_back(argv[++i]);
    else if (arg == "--label" && has_value) request.label = argv[++i];
    else if (arg == "--rates" && has_value) request.rates = numbers(argv[++i]);
    else if (arg == "--seeds" && has_value) request.seeds = std::atoi(argv[++i]);
    else if (arg == "--impacts" && has_value) request.impacts = std::atoll(argv[++i]);
    else if (request.scenario_file.empty() && arg.rfind("--", 0) != 0) request.scenario_file = arg;
    else throw wiper::ParameterError("argument", arg, "SCENARIO --label NAME [--set k=v] [--rates a,b] [--seeds N] [--impacts N]");
  }
  if (request.scenario_file.empty()) throw wiper::ParameterError("SCENARIO", "(none)", "a scenario file");
  if (request.seeds < 1) throw wiper::ParameterError("--seeds", std::to_string(request.seeds), "at least 1");
  if (request.impacts < 1) throw wiper::ParameterError("--impacts", std::to_string(request.impacts), "at least 1");
  return request;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wiper;
  try {
    const Request request = parse(argc, argv);
    std::printf("label,miss_probability,seed,outcome,impacts\n");
    for (const double rate : request.rates)
      for (int seed = 1; seed <= request.seeds; ++seed) {
        scenario::LoadOptions options;
        options.overrides = request.overrides;
        options.overrides.push_back("sensor.miss_probability=" + format_number(rate));
        options.overrides.push_back("seed=" + std::to_string(seed));
        options.overrides.push_back("stop.impacts=" + std::to_string(request.impacts));
        options.overrides.push_back("stop.duration_s=");  // impacts alone end a run
        const scenario::Scenario s = scenario::load_scenario(request.scenario_file, options);
        const closed_loop::ClosedLoopResult result = faults::run_loop(s);
        std::printf("%s,%s,%d,%s,%zu\n", request.label.c_str(), format_number(rate).c_str(), seed,
                    closed_loop::to_string(result.outcome), result.true_impacts.size());
        std::fflush(stdout);
      }
  } catch (const std::exception& error) {
    std::cerr << "faults_survival: " << error.what() << "\n";
    return 2;
  }
  return 0;
}
