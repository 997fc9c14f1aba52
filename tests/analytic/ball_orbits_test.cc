#include "analytic/ball_orbits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/ball_exact.h"
#include "analytic/motion.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

constexpr double kOmega_radps = 2.0 * kPi * 1.1;

BallModel model_with(double e) {
  BallModel model;
  model.restitution = e;
  return model;
}

// A Gamma at `fraction` of the exact model's stable window (3.17).
double gamma_in_window(const BallModel& model, int n, double fraction) {
  const double lo = existence_gamma(model, n), hi = exact_stability_limit_gamma(model, n);
  return lo + fraction * (hi - lo);
}

// Holmes' fixed point, fed to the exact event-driven model, comes back to
// itself after n periods: v* = n pi g / omega, cos(phi*) = n pi (1-e)/((1+e) Gamma).
TEST(BallOrbits, HolmesOrbitIsAFixedPointOfTheExactModel) {
  for (const double e : {0.3, 0.5, 0.7, 0.9}) {
    for (const int n : {1, 2}) {
      const BallModel model = model_with(e);
      const double amplitude =
          ball_amplitude_m(model, gamma_in_window(model, n, 0.5), kOmega_radps);
      const BallOrbit orbit = period_n_orbit(model, amplitude, kOmega_radps, n);
      EXPECT_GT(std::sin(orbit.phase_rad), 0.0);  // decelerating branch
      EXPECT_LT(orbit.impact_acceleration_mps2, 0.0);
      EXPECT_NEAR(orbit.velocity_mps, n * kPi * model.g_mps2 / kOmega_radps, 1e-12);
      const SinusoidalMotion paddle(amplitude, kOmega_radps);
      const BallStep step = step_ball_exact(model, paddle, orbit.fixed_point);
      ASSERT_EQ(step.event, BallEvent::kImpact) << e << " " << n;
      const double phase = kOmega_radps * (step.next.t_s - orbit.flight_time_s);
      EXPECT_LT(std::abs(step.next.v_mps / orbit.velocity_mps - 1.0), 1e-10) << e << " " << n;
      EXPECT_LT(std::abs(phase / orbit.phase_rad - 1.0), 1e-10) << e << " " << n;
      EXPECT_NEAR(step.v_before_mps, -orbit.velocity_mps, 1e-10 * orbit.velocity_mps);
    }
  }
}

TEST(BallOrbits, BelowTheExistenceEdgeThereIsNoOrbit) {
  const BallModel model = model_with(0.5);
  const double a_min = ball_amplitude_m(model, existence_gamma(model, 1), kOmega_radps);
  EXPECT_NO_THROW(period_n_orbit(model, a_min * (1.0 + 1e-9), kOmega_radps, 1));
  try {
    period_n_orbit(model, 0.99 * a_min, kOmega_radps, 1);
    FAIL() << "an orbit below the existence edge";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.name(), "amplitude_m");
    EXPECT_NE(error.value().find(format_number(0.99 * a_min)), std::string::npos);
    EXPECT_NE(error.allowed().find(format_number(a_min)), std::string::npos);
  }
  // Period two needs twice the amplitude.
  EXPECT_THROW(period_n_orbit(model, 1.5 * a_min, kOmega_radps, 2), ParameterError);
}

// One exact step conserves phase-space area up to e^2 at the orbit (e for the
// map, see ball_map_test).
TEST(BallOrbits, ExactJacobianHasDeterminantESquared) {
  for (const double e : {0.3, 0.5, 0.7, 0.9}) {
    for (const int n : {1, 2}) {
      const BallModel model = model_with(e);
      const double amplitude =
          ball_amplitude_m(model, gamma_in_window(model, n, 0.4), kOmega_radps);
      const Eigen::Matrix2d jacobian =
          finite_difference_jacobian(model, amplitude, kOmega_radps, n, BallDynamics::kExact);
      EXPECT_NEAR(jacobian.determinant(), e * e, 1e-7) << e << " " << n;
    }
  }
}

// (4.1) corrected is the exact model's Jacobian; the printed (4.1), with the
// (1, 1+e) entries of A~ and C~ swapped, is not: its determinant is e^2 (1+e).
TEST(BallOrbits, CorrectedEq41IsTheExactJacobianAndThePrintedOneIsNot) {
  for (const double e : {0.3, 0.5, 0.7}) {
    for (const int n : {1, 2}) {
      const BallModel model = model_with(e);
      const double amplitude =
          ball_amplitude_m(model, gamma_in_window(model, n, 0.7), kOmega_radps);
      const Eigen::Matrix2d measured =
          finite_difference_jacobian(model, amplitude, kOmega_radps, n, BallDynamics::kExact);
      const BallLinearization corrected =
          ball_linearization(model, amplitude, kOmega_radps, n, Eq41Form::kCorrected);
      const BallLinearization printed =
          ball_linearization(model, amplitude, kOmega_radps, n, Eq41Form::kPrinted);
      EXPECT_LT((corrected.a_bb() - measured).cwiseAbs().maxCoeff(), 1e-6) << e << " " << n;
      EXPECT_GT((printed.a_bb() - measured).cwiseAbs().maxCoeff(), 0.1) << e << " " << n;
      EXPECT_NEAR(corrected.a_bb().determinant(), e * e, 1e-12);
      EXPECT_NEAR(printed.a_bb().determinant(), e * e * (1.0 + e), 1e-12);
      // B~'s entry is (1 + e) times the scaled impact acceleration, in both forms.
      const BallOrbit orbit = period_n_orbit(model, amplitude, kOmega_radps, n);
      EXPECT_NEAR(printed.b_tilde(0),
                  (1.0 + e) * orbit.impact_acceleration_mps2 / model.g_mps2, 1e-12);
    }
  }
}

// The numeric period-doubling edge of the exact model is (3.17), for several
// e, n and two frequencies (the window depends on Gamma alone).
TEST(BallOrbits, ExactPeriodDoublingEdgeIsEq317) {
  for (const double e : {0.3, 0.5, 0.7, 0.9}) {
    for (const int n : {1, 2}) {
      const BallModel model = model_with(e);
      for (const double w : {kOmega_radps, 7.0}) {
        const double edge = numeric_period_doubling_gamma(model, n, BallDynamics::kExact, w);
        EXPECT_NEAR(edge / exact_stability_limit_gamma(model, n), 1.0, 1e-6) << e << " " << n;
      }
    }
  }
  const BallModel model = model_with(0.5);
  EXPECT_NEAR(numeric_period_doubling_gamma(model, 1, BallDynamics::kExact, kOmega_radps), 1.527,
              5e-4);
}

double spectral_radius(const Eigen::Matrix2d& jacobian) {
  return jacobian_eigenvalues(jacobian).cwiseAbs().maxCoeff();
}

// Strictly inside the window both eigenvalues are inside the unit circle; just
// above its upper edge one real eigenvalue is below -1. Between the map's edge
// and (3.17) the exact orbit is stable while the map's is not.
TEST(BallOrbits, EigenvaluesLeaveTheUnitCircleAtTheUpperEdge) {
  for (const double e : {0.3, 0.5, 0.7}) {
    for (const int n : {1, 2}) {
      const BallModel model = model_with(e);
      for (const double fraction : {0.02, 0.25, 0.5, 0.75, 0.98}) {
        const double amplitude =
            ball_amplitude_m(model, gamma_in_window(model, n, fraction), kOmega_radps);
        EXPECT_LT(spectral_radius(finite_difference_jacobian(model, amplitude, kOmega_radps, n,
                                                             BallDynamics::kExact)),
                  1.0)
            << e << " " << n << " " << fraction;
      }
      const double above = ball_amplitude_m(
          model, exact_stability_limit_gamma(model, n) * (1.0 + 1e-3), kOmega_radps);
      const Eigen::Matrix2d beyond =
          finite_difference_jacobian(model, above, kOmega_radps, n, BallDynamics::kExact);
      EXPECT_TRUE(beyond_period_doubling(beyond)) << e << " " << n;
      EXPECT_GT(spectral_radius(beyond), 1.0);

      const double gamma_between =
          0.5 * (map_stability_limit_gamma(model, n) + exact_stability_limit_gamma(model, n));
      const double between = ball_amplitude_m(model, gamma_between, kOmega_radps);
      EXPECT_LT(spectral_radius(finite_difference_jacobian(model, between, kOmega_radps, n,
                                                           BallDynamics::kExact)),
                1.0);
      EXPECT_TRUE(beyond_period_doubling(finite_difference_jacobian(
          model, between, kOmega_radps, n, BallDynamics::kSmallAmplitudeMap)));
    }
  }
}

// (3.19): at the period-doubling edge the impact acceleration is
// -2 (1+e^2)/(1+e)^2 g; at gamma_stat (4.20), the window's midpoint, the trace
// of the exact Jacobian vanishes (eigenvalues +-i e).
TEST(BallOrbits, ImpactAccelerationWindowAndGammaStat) {
  const double w = kOmega_radps;
  for (const double e : {0.3, 0.5, 0.7, 0.9}) {
    const BallModel model = model_with(e);
    const AccelerationWindow window = stable_impact_acceleration(model);
    EXPECT_EQ(window.upper_mps2, 0.0);
    const double edge = numeric_period_doubling_gamma(model, 1, BallDynamics::kExact, w);
    const BallOrbit at_edge = period_n_orbit(model, ball_amplitude_m(model, edge, w), w, 1);
    EXPECT_NEAR(at_edge.impact_acceleration_mps2 / window.lower_mps2, 1.0, 1e-6) << e;

    const double stat = gamma_stat_mps2(model);
    EXPECT_NEAR(stat, 0.5 * window.lower_mps2, 1e-12);
    // Gamma with A omega^2 sin(phi*) = -gamma_stat: Gamma^2 = (n pi (1-e)/(1+e))^2 + (stat/g)^2.
    const double gamma = std::hypot(existence_gamma(model, 1), stat / model.g_mps2);
    const double amplitude = ball_amplitude_m(model, gamma, w);
    EXPECT_NEAR(period_n_orbit(model, amplitude, w, 1).impact_acceleration_mps2, stat, 1e-9);
    const Eigen::Matrix2d jacobian =
        finite_difference_jacobian(model, amplitude, w, 1, BallDynamics::kExact);
    EXPECT_NEAR(jacobian.trace(), 0.0, 1e-7) << e;
    EXPECT_NEAR(spectral_radius(jacobian), e, 1e-7) << e;
  }
}

}  // namespace
}  // namespace wiper::analytic
