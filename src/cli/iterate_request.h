#pragma once
// What `wiper analytic iterate` asks of a model, and what it gets back.

#include <filesystem>
#include <string>

#include "cli/model_options.h"

namespace wiper::cli {

struct IterateRequest {
  ModelOptions model;
  int returns = 100;
  double perturbation = 0.01;
  std::filesystem::path out_dir = "out/iterate";
  bool skip_plot = false;
};

struct IterateOutcome {
  std::string impacts_csv;
  int returns_done = 0, steps_per_return = 1;
  double initial_error = 0, final_error = 0;
  double observed_rate = 0, spectral_radius = 0;
  std::string lost_reason;  // empty when every return was computed
};

IterateOutcome iterate_wedge(const IterateRequest& request);

}  // namespace wiper::cli
