#pragma once
// `wiper analytic iterate` and the Python module's perturbed_iteration(): a
// model iterated impact by impact from its perturbed fixed point, with the
// observed convergence rate beside the spectral radius of the linearisation.
// The impacts come back as a table (the program writes it as impacts.csv).

#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "analytic/analytic_report.h"
#include "analytic/model_parameters.h"

namespace wiper::analytic {

struct IterationRequest {
  ModelParameters model;
  int returns = 100;
  double perturbation = 0.01;
  // Refuses returns outside [1, 1e8] and a perturbation outside [0, 0.5].
  void validate() const;
};

// A table of typed cells: counts stay integers, names stay text.
using TableCell = std::variant<int, double, std::string>;
struct IterationTable {
  std::vector<std::string> columns;
  std::vector<std::vector<TableCell>> rows;

  class Row {
   public:
    explicit Row(std::vector<TableCell>& cells) : cells_(cells) {}
    Row& add(int value);
    Row& add(double value);
    Row& add(const char* text);

   private:
    std::vector<TableCell>& cells_;
  };
  Row add_row() { return Row(rows.emplace_back()); }
};

struct IterationOutcome {
  IterationTable impacts;
  int returns_done = 0, steps_per_return = 1;
  double initial_error = 0, final_error = 0;
  double observed_rate = 0, spectral_radius = 0;
  std::string lost_reason;  // empty when every return was computed
  int error_column = 7;     // the error's column in the table (1-based, for plots)
  std::vector<std::tuple<std::string, double, std::string>> extra;  // model-specific figures
};

// The geometric-mean contraction per element of a decaying error sequence, over
// its second half, ignoring the tail that has reached rounding level (which
// would flatten the estimate): the observed counterpart of a spectral radius.
double contraction_rate(const std::vector<double>& errors);

// Validates the request, then iterates the model it names. Throws
// ParameterError for parameters the model refuses or an orbit that does not
// exist; a puck or ball lost on the way is the outcome's lost_reason.
IterationOutcome perturbed_iteration(const IterationRequest& request);

// The outcome's figures as the program reports them: the request's parameters
// and the named quantities (returns, errors, rates, the model's extra figures).
AnalyticReport iteration_report(const IterationRequest& request, const IterationOutcome& outcome);

IterationOutcome iterate_ball(const IterationRequest& request);
IterationOutcome iterate_wedge(const IterationRequest& request);
IterationOutcome iterate_planar(const IterationRequest& request);

}  // namespace wiper::analytic
