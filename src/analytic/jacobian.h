#pragma once
// Finite-difference Jacobians of maps, and the spectral verdict on a fixed point.

#include <Eigen/Dense>
#include <complex>
#include <functional>
#include <vector>

namespace wiper::analytic {

using VectorMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

// Central differences: column j is (f(x + h_j e_j) - f(x - h_j e_j)) / (2 h_j),
// with h_j = relative_step * max(|x_j|, scale_j). Truncation error O(h^2).
Eigen::MatrixXd finite_difference_jacobian(const VectorMap& f, const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& scale,
                                           double relative_step = 1e-6);

enum class Verdict {
  kExponentiallyStable,  // every eigenvalue strictly inside the unit circle
  kMarginal,             // the largest on the unit circle (within the tolerance)
  kUnstable,             // one outside
};
const char* to_string(Verdict verdict);

struct Spectrum {
  std::vector<std::complex<double>> eigenvalues;  // sorted by decreasing modulus
  double spectral_radius = 0;
  Verdict verdict = Verdict::kUnstable;
};

Spectrum analyse_spectrum(const Eigen::MatrixXd& jacobian, double unit_circle_tolerance = 1e-6);

}  // namespace wiper::analytic
