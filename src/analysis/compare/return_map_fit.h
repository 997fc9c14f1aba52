#pragma once
// The return map of a model known only by running it (the physics plant, the
// exact planar model), linearised: its fixed point by Newton's method, and its
// Jacobian by least squares over small perturbations of that point,
//   P(x0 + dx_i) = c + J dx_i,   i = 1..12,
// the perturbations being +-h along each axis and along two combined
// directions (rows of a Hadamard matrix times h), so that the fit is
// over-determined and its residual tells noise and curvature from a linear
// map, while opposite pairs keep curvature out of the Jacobian (O(h^2)). h_j = relative_step
// times the largest of |x0_1..3| (the orbit's own scale, as in return_map.h's
// finite differences), for every coordinate alike.

#include <Eigen/Core>
#include <functional>
#include <string>

#include "analytic/jacobian.h"

namespace wiper::compare {

struct ShotResult {
  bool ok = false;
  std::string reason;  // why not, when !ok
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
};
using ReturnMapShot = std::function<ShotResult(const Eigen::Vector4d&)>;

struct FitOptions {
  double relative_step = 1e-4;
  int newton_iterations = 4;
  double fixed_point_tolerance = 1e-12;  // max |P(x) - x| that ends Newton early
};

struct ReturnMapFit {
  bool ok = false;
  std::string reason;
  Eigen::Vector4d fixed_point = Eigen::Vector4d::Zero();
  double start_residual = NAN;  // max |P(x) - x| where Newton started
  double residual = NAN;        // ... at the fixed point returned
  int newton_steps = 0, shots = 0;
  double step = 0;              // h
  Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
  double fit_residual = NAN;    // RMS of the fit's residuals over h
  analytic::Spectrum spectrum;
};

ReturnMapFit fit_return_map(const ReturnMapShot& shot, const Eigen::Vector4d& start,
                            const FitOptions& options = {});

}  // namespace wiper::compare
