#include "analytic/jacobian.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/enum_names.h"

namespace wiper::analytic {

Eigen::MatrixXd finite_difference_jacobian(const VectorMap& f, const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& scale, double relative_step) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd jacobian;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = relative_step * std::max(std::abs(x[j]), scale[j]);
    Eigen::VectorXd plus = x, minus = x;
    plus[j] += h;
    minus[j] -= h;
    const Eigen::VectorXd column = (f(plus) - f(minus)) / (2.0 * h);
    if (j == 0) jacobian.resize(column.size(), n);
    jacobian.col(j) = column;
  }
  return jacobian;
}

const char* to_string(Verdict verdict) {
  return enum_name<Verdict::kUnstable>(verdict, {"stable", "marginal", "unstable"});
}

Spectrum analyse_spectrum(const Eigen::MatrixXd& jacobian, double unit_circle_tolerance) {
  Spectrum spectrum;
  if (!jacobian.allFinite()) {
    spectrum.spectral_radius = std::numeric_limits<double>::quiet_NaN();
    return spectrum;  // verdict kUnstable: nothing can be claimed
  }
  Eigen::EigenSolver<Eigen::MatrixXd> solver(jacobian, /*computeEigenvectors=*/false);
  const auto& values = solver.eigenvalues();
  spectrum.eigenvalues.assign(values.data(), values.data() + values.size());
  std::sort(spectrum.eigenvalues.begin(), spectrum.eigenvalues.end(),
            [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  spectrum.spectral_radius = spectrum.eigenvalues.empty() ? 0.0 : std::abs(spectrum.eigenvalues[0]);
  if (spectrum.spectral_radius < 1.0 - unit_circle_tolerance)
    spectrum.verdict = Verdict::kExponentiallyStable;
  else if (spectrum.spectral_radius <= 1.0 + unit_circle_tolerance)
    spectrum.verdict = Verdict::kMarginal;
  else
    spectrum.verdict = Verdict::kUnstable;
  return spectrum;
}

}  // namespace wiper::analytic
