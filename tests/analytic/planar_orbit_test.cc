// Fixed points of the exact planar model (planar_orbit.h): Newton on its return
// map, checked against the model iterated freely and against B~.

#include "analytic/planar_orbit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/planar_projection.h"
#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "wedge_test_models.h"

namespace wiper::analytic {
namespace {

constexpr double kOmega = 1.1 * kPi;

using test::wiper_planar;

SinusoidalOrbit map_orbit(const PlanarModel& model, OrbitLabel label, double amplitude_deg) {
  return sinusoidal_orbit(wedge_model_of(model), Actuation::kRotational, label,
                          deg_to_rad(amplitude_deg), kOmega);
}

// The fixed point is a fixed point of the return map, and the Jacobian is the
// map's linearisation there: a small perturbation, iterated through the exact
// model itself, follows J^k to first order.
TEST(PlanarOrbit, FixedPointAndJacobianMatchTheIteratedModel) {
  const PlanarModel model = wiper_planar(40.0, 0.7, 0.10, 0.03);
  const PlanarFixedPoint fixed = planar_fixed_point(model, {1, 1}, deg_to_rad(9.0), kOmega);
  ASSERT_EQ(fixed.spectrum.verdict, Verdict::kExponentiallyStable) << fixed.spectrum.spectral_radius;
  const PlanarReturnMap map(model, map_orbit(model, {1, 1}, 9.0));
  const auto image = map.apply(fixed.x);
  ASSERT_TRUE(image.ok) << image.reason;
  EXPECT_LT((image.x - fixed.x).norm() / map.scale(), 1e-9);
  const Eigen::Vector4d delta(1e-6 * map.scale(), -2e-6 * map.scale(), 1.5e-6 * map.scale(),
                              1e-6 * map.scale());
  Eigen::Vector4d x = fixed.x + delta, linear = delta;
  for (int k = 1; k <= 10; ++k) {
    const auto next = map.apply(x);
    ASSERT_TRUE(next.ok) << next.reason;
    x = next.x;
    linear = fixed.jacobian * linear;
    EXPECT_LT(((x - fixed.x) - linear).norm(), 1e-3 * linear.norm()) << "return " << k;
  }
}

// A point puck on one pivot: at mu = 0 the exact model sees B~'s edge and edge
// velocity, so B~'s fixed point is the exact one; only the Jacobian differs.
TEST(PlanarOrbit, PointPuckOnOnePivotHasBTildesFixedPoint) {
  const PlanarModel model = wiper_planar(40.0, 0.7);
  const PlanarFixedPoint fixed = planar_fixed_point(model, {1, 1}, deg_to_rad(9.0), kOmega);
  EXPECT_LT((fixed.x - fixed.map_x).norm() / fixed.map_x.norm(), 1e-9);
  EXPECT_TRUE(fixed.continuation.empty());
  EXPECT_EQ(fixed.steps, 1);
}

// The period-two (2, 1) orbit: two impacts per return.
TEST(PlanarOrbit, PeriodTwoFixedPoint) {
  const PlanarModel model = wiper_planar(43.0, 0.5);
  // The lab's frequency: at 1.1 pi rad/s the orbit's impacts lie beyond 1.2 m arms.
  const PlanarFixedPoint fixed = planar_fixed_point(model, {2, 1}, deg_to_rad(7.6), 6.4);
  EXPECT_EQ(fixed.steps, 2);
  EXPECT_LE(fixed.residual, 1e-10);
  EXPECT_LT((fixed.x - fixed.map_x).norm() / fixed.map_x.norm(), 1e-9);
}

// As the amplitude falls the exact spectrum approaches B~'s. The amplitude can
// only fall with the existence limit (6.58), which is proportional to
// (1 - e)/(1 + e): the family A = 1.5 A_min(e) with e -> 1. The gap between
// the spectral radii is first order in A (halving A halves it, about 0.57 A
// [rad]); both radii tend to 1, the exact one twice as fast:
// (1 - radius_exact) / (1 - radius_B~) -> 2, as the ideal physics of
// `wiper compare` measures (docs/compare.md: 0.976 against B~'s 0.988).
TEST(PlanarOrbit, SpectralRadiusApproachesBTildesAsTheAmplitudeFalls) {
  std::vector<double> gaps, amplitudes, ratios;
  for (double one_minus_e : {0.2, 0.1, 0.05, 0.025}) {
    const PlanarModel model = wiper_planar(40.0, 1.0 - one_minus_e);
    const WedgeModel wedge = wedge_model_of(model);
    const double amplitude =
        1.5 * minimum_amplitude(wedge, Actuation::kRotational, {1, 1}, kOmega);
    const PlanarFixedPoint fixed = planar_fixed_point(model, {1, 1}, amplitude, kOmega);
    const SinusoidalOrbit orbit =
        sinusoidal_orbit(wedge, Actuation::kRotational, {1, 1}, amplitude, kOmega);
    const double map_radius = orbit_spectrum(wedge, orbit).spectral_radius;
    const double exact_radius = fixed.spectrum.spectral_radius;
    gaps.push_back(map_radius - exact_radius);
    amplitudes.push_back(amplitude);
    ratios.push_back((1.0 - exact_radius) / (1.0 - map_radius));
  }
  for (size_t i = 0; i < gaps.size(); ++i) {
    EXPECT_GT(gaps[i], 0.0);
    EXPECT_NEAR(gaps[i] / amplitudes[i], 0.56, 0.03) << "A " << amplitudes[i];
    EXPECT_NEAR(ratios[i], 2.0, 0.03) << "A " << amplitudes[i];
  }
  for (size_t i = 1; i < gaps.size(); ++i) {
    const double order =
        std::log(gaps[i - 1] / gaps[i]) / std::log(amplitudes[i - 1] / amplitudes[i]);
    EXPECT_NEAR(order, 1.0, 0.05) << "A " << amplitudes[i];
  }
}

// Bad requests name the amplitude: no B~ orbit there, or Newton fails (arms
// too short to hold the orbit: the puck flies over their ends).
TEST(PlanarOrbit, RefusalsNameTheAmplitudeAndWhatWasTried) {
  const PlanarModel model = wiper_planar(40.0, 0.7);
  try {
    planar_fixed_point(model, {1, 1}, deg_to_rad(0.5), kOmega);
    FAIL() << "accepted an amplitude below the existence limit";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.name(), "amplitude_deg");
  }
  const PlanarModel short_arms = wiper_planar(40.0, 0.7, 0.0, 0.0, 0.2);
  try {
    planar_fixed_point(short_arms, {1, 1}, deg_to_rad(9.0), kOmega);
    FAIL() << "found an orbit beyond the arms' ends";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.name(), "amplitude_deg");
    const std::string what = error.what();
    EXPECT_NE(what.find("Newton"), std::string::npos) << what;
    EXPECT_NE(what.find("over the end"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace wiper::analytic
