#include "analysis/compare/return_map_fit.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace wiper::compare {

namespace {

// Two combined directions (rows of a Hadamard matrix), each taken with both
// signs like the axes: every perturbation comes with its opposite, so that the
// map's even (quadratic) terms fall into the intercept and leave the Jacobian
// with an O(h^2) error, as central differences do.
constexpr std::array<std::array<double, 4>, 2> kCombined{{{1, -1, 1, -1}, {1, 1, -1, -1}}};

struct LocalFit {
  bool ok = false;
  std::string reason;
  Eigen::Vector4d image = Eigen::Vector4d::Zero();  // P(x0)
  Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
  double fit_residual = NAN;
};

LocalFit fit_at(const ReturnMapShot& shot, const Eigen::Vector4d& x0, double h, int& shots) {
  std::vector<Eigen::Vector4d> steps;
  for (int j = 0; j < 4; ++j)
    for (const double sign : {1.0, -1.0}) steps.push_back(sign * h * Eigen::Vector4d::Unit(j));
  for (const auto& row : kCombined)
    for (const double sign : {1.0, -1.0}) steps.push_back(sign * h * Eigen::Vector4d(row[0], row[1], row[2], row[3]));
  LocalFit fit;
  const ShotResult centre = shot(x0);
  ++shots;
  if (!centre.ok) {
    fit.reason = "at the fixed point estimate: " + centre.reason;
    return fit;
  }
  fit.image = centre.x;
  const int n = static_cast<int>(steps.size()) + 1;
  Eigen::MatrixXd design(n, 5), images(n, 4);
  design.row(0) << 1, 0, 0, 0, 0;
  images.row(0) = centre.x.transpose();
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector4d& dx = steps[static_cast<std::size_t>(i - 1)];
    const ShotResult r = shot(x0 + dx);
    ++shots;
    if (!r.ok) {
      fit.reason = "a perturbed start: " + r.reason;
      return fit;
    }
    design.row(i) << 1, dx.transpose() / h;  // columns scaled to O(1) for the solver
    images.row(i) = r.x.transpose();
  }
  const Eigen::MatrixXd beta = design.colPivHouseholderQr().solve(images);  // 5 x 4
  fit.jacobian = beta.bottomRows(4).transpose() / h;
  const Eigen::MatrixXd residuals = design * beta - images;
  fit.fit_residual = std::sqrt(residuals.squaredNorm() / static_cast<double>(residuals.size())) / h;
  fit.ok = true;
  return fit;
}

}  // namespace

ReturnMapFit fit_return_map(const ReturnMapShot& shot, const Eigen::Vector4d& start, const FitOptions& options) {
  ReturnMapFit out;
  out.step = options.relative_step * start.head<3>().cwiseAbs().maxCoeff();
  Eigen::Vector4d x = start;
  for (int iteration = 0;; ++iteration) {
    const LocalFit fit = fit_at(shot, x, out.step, out.shots);
    if (!fit.ok) {
      if (out.ok) break;  // keep the last good linearisation
      out.reason = fit.reason;
      return out;
    }
    const double residual = (fit.image - x).cwiseAbs().maxCoeff();
    if (iteration == 0) out.start_residual = residual;
    // Newton stops where it no longer helps (the shots' own noise).
    if (out.ok && !(residual < out.residual)) break;
    out.ok = true;
    out.fixed_point = x;
    out.residual = residual;
    out.jacobian = fit.jacobian;
    out.fit_residual = fit.fit_residual;
    out.newton_steps = iteration;
    if (residual <= options.fixed_point_tolerance || iteration >= options.newton_iterations) break;
    const Eigen::Matrix4d a = fit.jacobian - Eigen::Matrix4d::Identity();
    x = x - a.fullPivLu().solve(fit.image - x);
  }
  out.spectrum = analytic::analyse_spectrum(out.jacobian);
  return out;
}

}  // namespace wiper::compare
