#include "analytic/closed_form_jacobians.h"

#include <gtest/gtest.h>

#include "wedge_test_models.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <tuple>
#include <vector>

#include "analytic/motion.h"
#include "analytic/return_map.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

using C = EquationForm;

// Central differences of the maps agree with an exact Jacobian to ~1e-9 on
// these O(1-10) entries; the misprints are O(0.1) or larger.
constexpr double kFdTolerance = 1e-6;
constexpr double kOmega = 1.1 * kPi;

WedgeModel model_at(double theta_deg, double e) { return test::wiper_wedge(theta_deg, e); }

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// The numbers quoted in docs/theory-notes.md come from these lines.
void report(const char* what, double value) { std::printf("[measured] %s: %.3g\n", what, value); }

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& m) {
  return analyse_spectrum(m).eigenvalues;
}

double distance_to_one(const Eigen::MatrixXd& m) {
  double best = INFINITY;
  for (auto lambda : eigenvalues(m)) best = std::min(best, std::abs(lambda - 1.0));
  return best;
}

// (6.13) and (6.14): B at the unactuated elastic period-one orbit.
TEST(ClosedFormJacobians, Eq613IsTheJacobianOfBAtTheElasticPeriodOneOrbit) {
  const FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  double worst = 0;
  for (double theta : {20.0, 30.0, 40.0, 45.0, 50.0, 60.0, 70.0}) {
    const WedgeModel model = model_at(theta, 1.0);
    const UnactuatedPeriodOne orbit = unactuated_period_one(model, 3.0);
    const WedgeMapState state{0.0, Edge::kRight, 0.0, orbit.Vn, orbit.R};
    const Eigen::Matrix3d fd =
        linear_map_jacobian_fd(model, motions, state, model.g_mps2 / orbit.Vn);
    const Eigen::Matrix3d printed = linear_period_one_jacobian(model.alpha());
    worst = std::max(worst, max_abs(printed - fd));
    EXPECT_LT(max_abs(printed - fd), kFdTolerance) << "theta " << theta;
    // (6.14) are the eigenvalues of (6.13): the characteristic polynomial
    // vanishes at each of them.
    const Eigen::Matrix3cd Mc = printed.cast<std::complex<double>>();
    for (auto lambda : linear_period_one_eigenvalues(model.alpha())) {
      const Eigen::Matrix3cd shifted = Mc - lambda * Eigen::Matrix3cd::Identity();
      EXPECT_LT(std::abs(shifted.determinant()), 1e-12) << "theta " << theta << " " << lambda;
    }
  }
  report("(6.13) printed vs FD, max abs entry", worst);
}

// Proposition 3 from the finite-difference spectrum of B itself.
TEST(ClosedFormJacobians, Proposition3FromTheSpectrumOfB) {
  const FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  auto fd_at = [&](double theta) {
    const WedgeModel model = model_at(theta, 1.0);
    const UnactuatedPeriodOne orbit = unactuated_period_one(model, 3.0);
    return linear_map_jacobian_fd(model, motions, {0.0, Edge::kRight, 0.0, orbit.Vn, orbit.R},
                                  model.g_mps2 / orbit.Vn);
  };
  for (double theta : {20.0, 30.0, 40.0, 44.0}) {  // alpha < 1: marginal
    const auto values = eigenvalues(fd_at(theta));
    int on_circle_complex = 0, unit = 0;
    for (auto lambda : values) {
      EXPECT_NEAR(std::abs(lambda), 1.0, 1e-6) << "theta " << theta << " " << lambda;
      if (std::abs(lambda - 1.0) < 1e-6) ++unit;
      else if (std::abs(lambda.imag()) > 1e-3) ++on_circle_complex;
    }
    EXPECT_EQ(unit, 1) << "theta " << theta;
    EXPECT_EQ(on_circle_complex, 2) << "theta " << theta;
  }
  {  // alpha = 1: -1 twice, a Jordan block (rank(M + I) = 2), hence unstable.
    const Eigen::Matrix3d M = linear_period_one_jacobian(1.0);
    for (int i : {1, 2}) EXPECT_LT(std::abs(linear_period_one_eigenvalues(1.0)[i] + 1.0), 1e-12);
    EXPECT_EQ(Eigen::FullPivLU<Eigen::Matrix3d>(M + Eigen::Matrix3d::Identity()).rank(), 2);
    // A Jordan block is fragile (an entry error eps can split it by sqrt(eps));
    // the FD matrix's pair still sits at -1 to 1e-10 here.
    int near_minus_one = 0;
    double split = 0;
    for (auto lambda : eigenvalues(fd_at(45.0))) {
      if (std::abs(lambda + 1.0) > 1e-6) continue;
      ++near_minus_one;
      split = std::max(split, std::abs(lambda + 1.0));
    }
    EXPECT_EQ(near_minus_one, 2);
    report("(6.14) alpha = 1, FD eigenvalues' distance from -1", split);
  }
  for (double theta : {46.0, 50.0, 60.0, 70.0}) {  // alpha > 1: exponentially unstable
    const auto values = eigenvalues(fd_at(theta));
    int outside = 0;
    for (auto lambda : values) {
      EXPECT_LT(std::abs(lambda.imag()), 1e-9) << "theta " << theta << " " << lambda;
      outside += std::abs(lambda) > 1.0 + 1e-3;
    }
    EXPECT_EQ(outside, 1) << "theta " << theta;
    EXPECT_LT(distance_to_one(fd_at(theta)), 1e-6);
  }
}

struct LinearPeriodTwo {
  WedgeModel model;
  UnactuatedPeriodTwo orbit;
  ConstantRateMotion right, left;
  double tau1 = 0, R_scale = 0;
  WedgeMapState at_right() const {
    return {0.0, Edge::kRight, orbit.Vr_right, orbit.Vn_right, orbit.R};
  }
  WedgeMapState at_left() const {
    return {0.0, Edge::kLeft, orbit.Vr_left, orbit.Vn_left, orbit.R};
  }
  EdgeMotions motions() const { return {&right, &left}; }
};

// The elastic wedge's period-two orbit with |Vn^r*| = tau1 |Vn^l*|, its edges
// pushed at the constant intrinsic speeds (6.24).
LinearPeriodTwo linear_period_two(double theta, double tau1) {
  const WedgeModel model = model_at(theta, 1.0);
  const UnactuatedPeriodTwo orbit = unactuated_period_two(model, 2.0 * tau1, 2.0);
  const double s = std::sin(model.theta_rad);
  return {model, orbit, ConstantRateMotion(orbit.edge_speed_right * s),
          ConstantRateMotion(orbit.edge_speed_left * s), tau1,
          model.g_mps2 / std::sqrt(orbit.Vn_right * orbit.Vn_left)};
}

const std::vector<std::tuple<double, double>> kPeriodTwoCases = {
    {30.0, 1.3}, {30.0, 0.7}, {40.0, 1.2}, {40.0, 0.9}, {55.0, 1.3}, {55.0, 0.8}};

// (6.36): M_1 is the step leaving the left edge, M_2 the one leaving the right
// edge; row 1 is right as printed, rows 2 and 3 are not.
TEST(ClosedFormJacobians, Eq636RowsTwoAndThreeAreMisprinted) {
  double worst_corrected = 0, best_printed = INFINITY, worst_printed = 0, worst_row1 = 0;
  for (auto [theta, tau1] : kPeriodTwoCases) {
    const LinearPeriodTwo p = linear_period_two(theta, tau1);
    const EdgeMotions motions = p.motions();
    const MapStep first = step_linear_map(p.model, motions, p.at_left());
    ASSERT_EQ(first.status, MapStatus::kOk);
    ASSERT_NEAR(first.next.Vn, p.orbit.Vn_right, 1e-12);  // the orbit is a fixed point
    const double alpha = p.model.alpha();
    for (auto [from, tau] : {std::tuple{p.at_left(), tau1}, std::tuple{p.at_right(), 1.0 / tau1}}) {
      const Eigen::Matrix3d fd = linear_map_jacobian_fd(p.model, motions, from, p.R_scale);
      const Eigen::Matrix3d corrected = linear_period_two_step_jacobian(alpha, tau, C::kCorrected);
      const Eigen::Matrix3d printed = linear_period_two_step_jacobian(alpha, tau, C::kPrinted);
      EXPECT_LT(max_abs(corrected - fd), kFdTolerance) << "theta " << theta << " tau " << tau;
      EXPECT_LT(max_abs(printed.row(0) - fd.row(0)), kFdTolerance) << "theta " << theta;
      const double rows23 = max_abs(printed.bottomRows(2) - fd.bottomRows(2));
      EXPECT_GT(rows23, 1e-2) << "theta " << theta << " tau " << tau;
      EXPECT_NEAR(corrected.determinant(), 1.0, 1e-12);  // the elastic flight preserves area
      worst_corrected = std::max(worst_corrected, max_abs(corrected - fd));
      worst_row1 = std::max(worst_row1, max_abs(printed.row(0) - fd.row(0)));
      best_printed = std::min(best_printed, rows23);
      worst_printed = std::max(worst_printed, rows23);
    }
  }
  report("(6.36) M_i corrected vs FD, max abs entry", worst_corrected);
  report("(6.36) M_i printed row 1 vs FD, max abs entry", worst_row1);
  report("(6.36) M_i printed rows 2-3 vs FD, smallest max abs entry", best_printed);
  report("(6.36) M_i printed rows 2-3 vs FD, largest max abs entry", worst_printed);
}

// (6.36): the printed product lacks the eigenvalue 1 of the orbit family; the
// corrected one is B^2's Jacobian, eigenvalue 1 included.
TEST(ClosedFormJacobians, Eq636ProductNeedsTheEigenvalueOne) {
  double worst = 0, printed_gap = INFINITY, printed_diff = INFINITY;
  for (auto [theta, tau1] : kPeriodTwoCases) {
    const LinearPeriodTwo p = linear_period_two(theta, tau1);
    const Eigen::Matrix3d fd =
        linear_map_jacobian_fd(p.model, p.motions(), p.at_left(), p.R_scale, 2);
    const double alpha = p.model.alpha();
    const Eigen::Matrix3d corrected = linear_period_two_jacobian(alpha, tau1, C::kCorrected);
    const Eigen::Matrix3d printed = linear_period_two_jacobian(alpha, tau1, C::kPrinted);
    EXPECT_LT(max_abs(corrected - fd), kFdTolerance) << "theta " << theta << " tau " << tau1;
    EXPECT_LT(distance_to_one(fd), 1e-6) << "theta " << theta << " tau " << tau1;
    EXPECT_LT(distance_to_one(corrected), 1e-6) << "theta " << theta << " tau " << tau1;
    EXPECT_GT(distance_to_one(printed), 1e-2) << "theta " << theta << " tau " << tau1;
    worst = std::max(worst, max_abs(corrected - fd));
    printed_gap = std::min(printed_gap, distance_to_one(printed));
    printed_diff = std::min(printed_diff, max_abs(printed - fd));
  }
  report("(6.36) M2 M1 corrected vs FD of B^2, max abs entry", worst);
  report("(6.36) M2 M1 printed vs FD of B^2, smallest max abs entry", printed_diff);
  report("(6.36) M2 M1 printed, smallest |lambda - 1|", printed_gap);
}

// Footnote 2 of (6.36): at tau = 1 both M_i reduce to (6.13). The corrected
// form does; the printed one does not (its row 2).
TEST(ClosedFormJacobians, Eq636ReducesToEq613AtEqualEnergies) {
  for (double theta : {20.0, 40.0, 60.0}) {
    const double alpha = std::tan(deg_to_rad(theta));
    const Eigen::Matrix3d p1 = linear_period_one_jacobian(alpha);
    EXPECT_LT(max_abs(linear_period_two_step_jacobian(alpha, 1.0, C::kCorrected) - p1), 1e-14);
    EXPECT_GT(max_abs(linear_period_two_step_jacobian(alpha, 1.0, C::kPrinted) - p1), 1e-2);
  }
}

SinusoidalOrbit rotational_orbit(const WedgeModel& model, OrbitLabel label, double factor,
                                 std::optional<double> rho = std::nullopt) {
  // (6.58) at cos(phi*) = 1.
  const double minimum = (1.0 - model.restitution) / (1.0 + model.restitution) * 2.0 *
                         model.alpha() / ((2 * label.m - 1) * kPi);
  return sinusoidal_orbit(model, Actuation::kRotational, label, factor * minimum, kOmega, rho);
}

// (6.64) against the one-step return map: only entry (1,4) is misprinted, and
// by exactly 4 e (1 + alpha^2)/(1 + e).
TEST(ClosedFormJacobians, Eq664OnlyEntry14IsMisprinted) {
  double worst = 0, worst_others = 0, worst_14 = 0;
  for (double theta : {25.0, 35.0, 45.0, 55.0}) {
    for (double e : {0.0, 0.3, 0.7, 0.9}) {
      for (int m : {1, 2}) {
        for (double factor : {1.3, 2.5}) {
          const WedgeModel model = model_at(theta, e);
          const SinusoidalOrbit orbit = rotational_orbit(model, {2 * m - 1, m}, factor);
          const Eigen::Matrix4d fd = OrbitReturnMap(model, orbit, 1).jacobian();
          const double a = model.alpha(), A = orbit.amplitude;
          const Eigen::Matrix4d corrected =
              rotational_period_one_jacobian(a, e, A, m, C::kCorrected);
          const Eigen::Matrix4d printed = rotational_period_one_jacobian(a, e, A, m, C::kPrinted);
          const double tolerance = kFdTolerance * std::max(1.0, max_abs(fd));
          EXPECT_LT(max_abs(corrected - fd), tolerance)
              << "theta " << theta << " e " << e << " m " << m << " factor " << factor;
          Eigen::Matrix4d others = printed - fd;
          const double d14 = others(0, 3);
          others(0, 3) = 0.0;
          EXPECT_LT(max_abs(others), tolerance) << "theta " << theta << " e " << e;
          EXPECT_NEAR(d14, -4.0 * e * (1.0 + a * a) / (1.0 + e), tolerance);
          worst = std::max(worst, max_abs(corrected - fd));
          worst_others = std::max(worst_others, max_abs(others));
          worst_14 = std::max(worst_14, std::abs(d14));
        }
      }
    }
  }
  report("(6.64) corrected vs FD, max abs entry", worst);
  report("(6.64) printed vs FD, entries other than (1,4)", worst_others);
  report("(6.64) printed vs FD, entry (1,4), largest", worst_14);
}

// (6.65): the determinant of the linearised return map is e.
TEST(ClosedFormJacobians, Eq665DeterminantIsE) {
  double worst = 0, printed_gap = INFINITY, printed_largest = 0, printed_matrix_gap = INFINITY;
  for (double theta : {25.0, 40.0, 55.0}) {
    for (double e : {0.0, 0.3, 0.7, 0.95, 1.0}) {
      for (int m : {1, 2}) {
        for (double factor : {1.3, 2.5}) {
          const WedgeModel model = model_at(theta, e);
          // e = 1 has no minimum amplitude; use the e = 0.5 one as a scale.
          const SinusoidalOrbit orbit =
              e < 1.0 ? rotational_orbit(model, {2 * m - 1, m}, factor)
                      : sinusoidal_orbit(model, Actuation::kRotational, {2 * m - 1, m},
                                         factor * deg_to_rad(2.0), kOmega);
          const double det = OrbitReturnMap(model, orbit, 1).jacobian().determinant();
          EXPECT_NEAR(det, rotational_period_one_determinant(model.alpha(), e, C::kCorrected),
                      1e-6)
              << "theta " << theta << " e " << e << " m " << m;
          worst = std::max(worst, std::abs(det - e));
          const double printed = rotational_period_one_determinant(model.alpha(), e, C::kPrinted);
          const double a2 = model.alpha() * model.alpha();
          // (6.65) = e + 4 alpha^2 e (1 - e)/((1 + e)(1 + alpha^2)): zero excess only at e = 0, 1.
          EXPECT_NEAR(printed - det, 4.0 * a2 * e * (1.0 - e) / ((1.0 + e) * (1.0 + a2)), 1e-6)
              << "theta " << theta << " e " << e;
          if (e > 0.0 && e < 1.0) {
            printed_gap = std::min(printed_gap, std::abs(printed - det));
            printed_largest = std::max(printed_largest, std::abs(printed - det));
            // The printed (6.64) has yet another determinant: its (1,4) misprint
            // times the cofactor 4 alpha^2 e/(1 + alpha^2)^2.
            const double of_printed =
                rotational_period_one_jacobian(model.alpha(), e, orbit.amplitude, m, C::kPrinted)
                    .determinant();
            EXPECT_NEAR(of_printed, e - 16.0 * a2 * e * e / ((1.0 + e) * (1.0 + a2)), 1e-9);
            printed_matrix_gap = std::min(printed_matrix_gap, std::abs(of_printed - printed));
          } else {
            EXPECT_NEAR(printed, det, 1e-6) << "theta " << theta << " e " << e;
          }
        }
      }
    }
  }
  report("(6.65) det of FD vs e, max abs", worst);
  report("(6.65) printed vs det of FD, smallest abs difference for e in (0,1)", printed_gap);
  report("(6.65) printed vs det of FD, largest abs difference", printed_largest);
  report("(6.65) printed vs det of printed (6.64), smallest abs difference", printed_matrix_gap);
}

const std::vector<std::tuple<int, int>> kSquareLabels = {{2, 1}, {3, 1}, {4, 2}, {1, 1}};

double square_minimum_amplitude(double e, OrbitLabel label) {
  const double eta = 2 * label.m - 1, nu = 2 * label.n - 2 * label.m + 1;
  return (1.0 - e) / (1.0 + e) * 2.0 * label.n / (kPi * eta * nu);  // cos(phi*) = 1 in (6.67)
}

// (6.67): single steps of B~ identify M~_1 as the step leaving the right edge.
TEST(ClosedFormJacobians, Eq667FirstMatrixIsTheStepLeavingTheRightEdge) {
  double worst = 0, printed_smallest = INFINITY, printed_largest = 0;
  for (auto [n, m] : kSquareLabels) {
    if (n == 2 * m - 1) continue;  // eta = nu: both steps are the same matrix
    for (double e : {0.4, 0.8}) {
      const WedgeModel model = model_at(45.0, e);
      const OrbitLabel label{n, m};
      const double A = 1.5 * square_minimum_amplitude(e, label);
      const SinusoidalOrbit orbit =
          sinusoidal_orbit(model, Actuation::kRotational, label, A, kOmega, 1.0);
      const OrbitReturnMap map(model, orbit, 2);
      const WedgeMapState right = orbit_state_right(orbit), left = orbit_state_left(orbit);
      WedgeMapState right_again = right;
      right_again.t_s = left.t_s + orbit.kinematics.flight_left_s;
      const Eigen::Matrix4d leave_right =
          rotational_step_jacobian_fd(model, map.motions(), right, left, kOmega);
      const Eigen::Matrix4d leave_left =
          rotational_step_jacobian_fd(model, map.motions(), left, right_again, kOmega);
      const int eta = 2 * m - 1, nu = 2 * n - 2 * m + 1;
      const Eigen::Matrix4d M1 = square_step_jacobian(e, A, eta, nu, C::kCorrected);
      const Eigen::Matrix4d M2 = square_step_jacobian(e, A, nu, eta, C::kCorrected);
      const double tolerance = kFdTolerance * std::max(1.0, max_abs(leave_right));
      EXPECT_LT(max_abs(M1 - leave_right), tolerance) << "(" << n << "," << m << ") e " << e;
      EXPECT_LT(max_abs(M2 - leave_left), tolerance) << "(" << n << "," << m << ") e " << e;
      EXPECT_GT(max_abs(M1 - leave_left), 1e-1) << "(" << n << "," << m << ") e " << e;
      worst = std::max({worst, max_abs(M1 - leave_right), max_abs(M2 - leave_left)});
      // As printed, only row 2 (beta and entry (2,3)) is wrong.
      Eigen::Matrix4d printed_error =
          square_step_jacobian(e, A, eta, nu, C::kPrinted) - leave_right;
      const double row2 = max_abs(printed_error.row(1));
      printed_error.row(1).setZero();
      EXPECT_LT(max_abs(printed_error), tolerance) << "(" << n << "," << m << ") e " << e;
      EXPECT_GT(row2, 1e-1) << "(" << n << "," << m << ") e " << e;
      printed_smallest = std::min(printed_smallest, row2);
      printed_largest = std::max(printed_largest, row2);
    }
  }
  report("(6.67) corrected single steps vs FD, max abs entry", worst);
  report("(6.67) printed M~_1 row 2 vs FD, smallest max abs entry", printed_smallest);
  report("(6.67) printed M~_1 row 2 vs FD, largest max abs entry", printed_largest);
}

// (6.66)-(6.67): M~_2 M~_1 is the two-step return map's Jacobian once beta and
// entry (2,3) are corrected; as printed it is right only for eta = nu.
TEST(ClosedFormJacobians, Eq667ProductMatchesTheDoubleReturnMap) {
  double worst = 0, printed_gap = INFINITY, printed_largest = 0, printed_equal = 0;
  for (auto [n, m] : kSquareLabels) {
    for (double e : {0.3, 0.6, 0.9}) {
      for (double factor : {1.2, 2.0}) {
        const WedgeModel model = model_at(45.0, e);
        const OrbitLabel label{n, m};
        const double A = factor * square_minimum_amplitude(e, label);
        const SinusoidalOrbit orbit =
            sinusoidal_orbit(model, Actuation::kRotational, label, A, kOmega, 1.0);
        const Eigen::Matrix4d fd = OrbitReturnMap(model, orbit, 2).jacobian();
        const Eigen::Matrix4d corrected = square_period_two_jacobian(e, A, label, C::kCorrected);
        const Eigen::Matrix4d printed = square_period_two_jacobian(e, A, label, C::kPrinted);
        const double tolerance = kFdTolerance * std::max(1.0, max_abs(fd));
        EXPECT_LT(max_abs(corrected - fd), tolerance) << "(" << n << "," << m << ") e " << e;
        worst = std::max(worst, max_abs(corrected - fd) / std::max(1.0, max_abs(fd)));
        if (n == 2 * m - 1) {
          EXPECT_LT(max_abs(printed - fd), tolerance) << "(" << n << "," << m << ") e " << e;
          printed_equal = std::max(printed_equal, max_abs(printed - fd));
          // eta = nu is the period-one orbit: (6.67) is corrected (6.64) at alpha = 1.
          const Eigen::Matrix4d p1 = rotational_period_one_jacobian(1.0, e, A, m, C::kCorrected);
          EXPECT_LT(max_abs(p1 * p1 - corrected), 1e-9 * max_abs(corrected));
        } else {
          EXPECT_GT(max_abs(printed - fd), 1e-1) << "(" << n << "," << m << ") e " << e;
          printed_gap = std::min(printed_gap, max_abs(printed - fd));
          printed_largest = std::max(printed_largest, max_abs(printed - fd));
        }
      }
    }
  }
  report("(6.67) M~2 M~1 corrected vs FD, max abs entry relative to max |FD|", worst);
  report("(6.67) M~2 M~1 printed vs FD, smallest max abs entry (eta != nu)", printed_gap);
  report("(6.67) M~2 M~1 printed vs FD, largest max abs entry (eta != nu)", printed_largest);
  report("(6.67) M~2 M~1 printed vs FD at eta = nu, max abs entry", printed_equal);
}

}  // namespace
}  // namespace wiper::analytic
