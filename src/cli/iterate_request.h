#pragma once
// What `wiper analytic iterate` asks of a model, and what it gets back.

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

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
  int error_column = 7;     // the error's column in impacts.csv (1-based, for plots)
  std::vector<std::tuple<std::string, double, std::string>> extra;  // model-specific figures
};

// The geometric-mean contraction per element of a decaying error sequence, over
// its second half, ignoring the tail that has reached rounding level (which
// would flatten the estimate): the observed counterpart of a spectral radius.
double contraction_rate(const std::vector<double>& errors);

IterateOutcome iterate_wedge(const IterateRequest& request);
IterateOutcome iterate_planar(const IterateRequest& request);

}  // namespace wiper::cli
