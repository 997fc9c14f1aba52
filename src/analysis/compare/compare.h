#pragma once
// `wiper compare`'s computation (docs/compare.md): the physics plant run in
// closed loop as the scenario asks, every command logged; then, from each
// physics impact, the next one as the exact planar model and the map B~
// (6.60) predict it (one_step.h); the steady state against the orbit's fixed
// point (steady_state.h); and the return map's Jacobian estimated from the
// physics and from the exact planar model (return_map_fit.h), beside the
// analytic one of return_map.h (6.63)-(6.66).
//
//   input   CompareSetup (compare_setup.h), CompareOptions
//   output  CompareResult: the run, the per-impact errors and their
//           statistics, the steady state, the Jacobians and their eigenvalues

#include <optional>
#include <string>
#include <vector>

#include "analysis/compare/compare_setup.h"
#include "analysis/compare/one_step.h"
#include "analysis/compare/return_map_fit.h"
#include "analysis/compare/steady_state.h"
#include "closed_loop/closed_loop.h"

namespace wiper::compare {

struct CompareOptions {
  bool jacobian = true;  // the Jacobian estimate needs the orbit (a sinusoidal controller)
  FitOptions fit;
};

struct JacobianComparison {
  double reference_t_s = 0;  // the right impact the shots start near
  Eigen::Vector4d analytic_fixed_point = Eigen::Vector4d::Zero();
  Eigen::Matrix4d analytic_jacobian = Eigen::Matrix4d::Zero();
  analytic::Spectrum analytic;  // B~'s, orbit_spectrum (return_map.h)
  ReturnMapFit physics, planar;
  // max |P(x_k) - x_k+1| of one shot from the reference impact k against the
  // run's own next impact: how well a shot reproduces the run it restarts.
  double physics_shot_error = NAN, planar_shot_error = NAN;
};

struct CompareResult {
  std::string name;
  std::string physics_mode;  // "ideal" or "full"
  closed_loop::ClosedLoopResult loop;
  std::vector<ImpactRecord> records;
  std::vector<ImpactComparison> impacts;  // impacts 2.. predicted from their predecessors
  ModelErrorStatistics planar_errors, map_errors;                // every impact
  ModelErrorStatistics planar_steady_errors, map_steady_errors;  // the steady window
  std::optional<SinusoidOrbit> orbit;
  std::optional<SteadyState> steady;
  std::optional<JacobianComparison> jacobian;
  std::vector<std::string> notes;  // what could not be computed, and why
};

CompareResult run_compare(const CompareSetup& setup, const CompareOptions& options = {});

}  // namespace wiper::compare
