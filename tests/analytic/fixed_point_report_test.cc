// The reports that `wiper analytic` and the Python module print, built by the
// library: their spectra are the orbits' own, their Jacobians the ones those
// spectra come from, and bad names and requests are refused by name.

#include "analytic/fixed_point_report.h"

#include <gtest/gtest.h>

#include <string>

#include "analytic/perturbed_iteration.h"
#include "analytic/return_map.h"
#include "core/parameter_error.h"

namespace wiper::analytic {
namespace {

ModelParameters rotational(double amplitude_deg) {
  ModelParameters parameters;
  parameters.kind = ModelKind::kRotational;
  parameters.amplitude_deg = amplitude_deg;
  return parameters;
}

TEST(FixedPointReport, WedgeSpectrumIsTheOrbitsAndComesFromItsJacobian) {
  for (const auto& [n, m] : {std::pair{1, 1}, std::pair{2, 1}}) {
    ModelParameters parameters = rotational(20.0);
    parameters.n = n;
    parameters.m = m;
    const AnalyticReport report = fixed_point_report(parameters);
    const SinusoidalOrbit orbit =
        sinusoidal_orbit(parameters.wedge_model(), Actuation::kRotational, parameters.label(),
                         parameters.amplitude(), parameters.omega_radps);
    const Spectrum expected = orbit_spectrum(parameters.wedge_model(), orbit);
    ASSERT_TRUE(report.spectrum.has_value());
    EXPECT_EQ(report.spectrum->eigenvalues, expected.eigenvalues);
    EXPECT_EQ(analyse_spectrum(report.jacobian).eigenvalues, expected.eigenvalues);
    EXPECT_EQ(report.fixed_point.size(), 4);
    EXPECT_EQ(report.jacobian.rows(), 4);
  }
}

TEST(FixedPointReport, BallJacobianIsTwoByTwoAndFixedPointAnImpactState) {
  ModelParameters parameters;
  parameters.kind = ModelKind::kBall;
  parameters.amplitude_m = 0.05;
  parameters.omega_radps = 12.0;
  const AnalyticReport report = fixed_point_report(parameters);
  EXPECT_EQ(report.jacobian.rows(), 2);
  ASSERT_EQ(report.fixed_point.size(), 3);
  EXPECT_GT(report.fixed_point[2], 0.0);  // the ball leaves the paddle upwards
  // Exact model: determinant e^2 at a periodic orbit (ball_exact.h).
  EXPECT_NEAR(report.jacobian.determinant(), 0.49, 1e-6);
}

TEST(FixedPointReport, ParametersKeepTheirTypes) {
  const AnalyticReport report = fixed_point_report(rotational(10.0));
  ASSERT_GE(report.parameters.size(), 5u);
  EXPECT_EQ(std::get<std::string>(report.parameters[0].second), "rotational");
  EXPECT_EQ(report.parameters[4].first, "n");
  EXPECT_EQ(std::get<int>(report.parameters[4].second), 1);
  EXPECT_EQ(std::get<double>(report.parameters[1].second), 40.0);
}

TEST(ModelParameters, KindsReadBackTheirNamesAndUnknownOnesAreRefused) {
  for (ModelKind kind : {ModelKind::kRotational, ModelKind::kLinear, ModelKind::kBall,
                         ModelKind::kBallMap, ModelKind::kPlanar})
    EXPECT_EQ(model_kind_named(to_string(kind)), kind);
  try {
    model_kind_named("wedge");
    FAIL() << "an unknown model was accepted";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.name(), "model");
    EXPECT_EQ(std::string(error.what()),
              "invalid model = wedge: allowed rotational, linear, ball, ball-map or planar");
  }
}

TEST(PerturbedIteration, RefusesReturnsAndPerturbationsOutOfRange) {
  IterationRequest request;
  request.model = rotational(10.0);
  request.returns = 0;
  EXPECT_THROW(perturbed_iteration(request), ParameterError);
  request.returns = 200;
  request.perturbation = 0.6;
  EXPECT_THROW(perturbed_iteration(request), ParameterError);
  request.perturbation = 0.01;
  const IterationOutcome outcome = perturbed_iteration(request);
  EXPECT_EQ(outcome.returns_done, 200);
  EXPECT_EQ(outcome.impacts.rows.size(), 201u);
  EXPECT_EQ(outcome.impacts.columns.size(), outcome.impacts.rows.front().size());
  // The error falls at about the spectral radius per return (0.924 at 10 deg).
  EXPECT_LT(outcome.final_error, 1e-4 * outcome.initial_error);
  EXPECT_NEAR(outcome.observed_rate, outcome.spectral_radius, 0.01);
}

}  // namespace
}  // namespace wiper::analytic
