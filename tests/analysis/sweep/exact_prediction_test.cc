// A stability map scored against the exact planar model (map.model: planar):
// the verdict is the exact fixed point's, at the point's own geometry and
// frequency, and a cell is on the orbit when it settles on the exact orbit's
// impacts, which are not B~'s once the pivots are apart.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/sweep/analytic_prediction.h"
#include "analysis/sweep/cell_derivations.h"
#include "analysis/sweep/stability_map.h"
#include "analytic/planar_dynamics.h"
#include "analytic/planar_orbit.h"
#include "analytic/planar_projection.h"
#include "analytic/wedge_orbits.h"
#include "core/units.h"

namespace wiper::sweep {
namespace {

constexpr double kG = 2.5390148324557287;  // 9.81 sin(15 deg)

MapSpec period_one(AnalyticModel model) {
  MapSpec map;
  map.x_key = "plant.theta_deg";
  map.y_key = "controller.parameters.amplitude_deg";
  map.analytic = AnalyticRegion::kPeriodOne;
  map.model = model;
  return map;
}

OrbitPoint point(double theta_deg, double e, double amplitude_deg, double omega, double d, double r) {
  OrbitPoint p{deg_to_rad(theta_deg), e, kG, deg_to_rad(amplitude_deg)};
  p.omega_radps = omega;
  p.pivot_separation_m = d;
  p.puck_radius_m = r;
  p.arm_length_m = 1.2;
  return p;
}

analytic::PlanarModel planar_of(const OrbitPoint& p) {
  analytic::PlanarModel model;
  model.geometry = {p.theta_rad, p.pivot_separation_m, p.arm_length_m, p.puck_radius_m};
  model.restitution = p.restitution;
  model.g_mps2 = p.g_mps2;
  return model;
}

// A point puck on one pivot: the exact orbit is B~'s (same impacts), its
// verdict the exact model's own (radius 0.84 against B~'s 0.92).
TEST(ExactPrediction, PointPuckOnOnePivotKeepsBTildesOrbitAndTakesTheExactRadius) {
  const OrbitPoint p = point(40, 0.7, 9, 1.1 * kPi, 0, 0);
  const AnalyticPrediction exact = predict(period_one(AnalyticModel::kPlanar), p);
  const AnalyticPrediction map = predict(period_one(AnalyticModel::kMap), p);
  ASSERT_TRUE(exact.exists);
  ASSERT_TRUE(exact.orbit);
  EXPECT_FALSE(map.orbit);
  const analytic::PlanarFixedPoint fixed =
      analytic::planar_fixed_point(planar_of(p), {1, 1}, p.amplitude_rad, p.omega_radps);
  EXPECT_NEAR(exact.spectral_radius, fixed.spectrum.spectral_radius, 1e-9);
  EXPECT_GT(map.spectral_radius - exact.spectral_radius, 0.05);
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      {p.theta_rad, p.restitution, p.g_mps2}, analytic::Actuation::kRotational, {1, 1}, p.amplitude_rad,
      p.omega_radps);
  for (int edge = 0; edge < 2; ++edge) {
    EXPECT_NEAR(exact.orbit->flight_after_s[edge], orbit.kinematics.flight_right_s, 1e-9);
    EXPECT_NEAR(exact.orbit->position_m[edge], orbit.kinematics.R * std::cos(p.theta_rad), 1e-9);
  }
  EXPECT_NEAR(std::remainder(exact.orbit->phase_rad[0] - orbit.phase_right_rad, 2 * kPi), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(exact.orbit->phase_rad[1] - orbit.phase_left_rad, 2 * kPi), 0.0, 1e-9);
}

// The machine's geometry (pivots 10 cm apart, a 3 cm puck): the exact orbit's
// impacts, iterated through the exact model from its fixed point, are the
// figures the cells are scored against, several percent from B~'s.
TEST(ExactPrediction, MachineGeometryScoresAgainstTheExactOrbitsImpacts) {
  const double omega = omega_for_impact_distance(deg_to_rad(40), kG, 1, 0.7);
  const OrbitPoint p = point(40, 0.5, 15, omega, 0.10, 0.03);
  const AnalyticPrediction exact = predict(period_one(AnalyticModel::kPlanar), p);
  ASSERT_TRUE(exact.exists && exact.orbit);
  EXPECT_TRUE(exact.stable) << exact.spectral_radius;
  EXPECT_FALSE(predict(period_one(AnalyticModel::kMap), p).stable);  // B~: above its region
  const analytic::PlanarModel model = planar_of(p);
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      {p.theta_rad, p.restitution, p.g_mps2}, analytic::Actuation::kRotational, {1, 1}, p.amplitude_rad, omega);
  const analytic::PlanarFixedPoint fixed = analytic::planar_fixed_point(model, {1, 1}, p.amplitude_rad, omega);
  const analytic::PlanarReturnMap map(model, orbit);
  const analytic::PlanarState start =
      analytic::to_planar_state(model.geometry, map.map().motions(), map.map().to_state(fixed.x));
  const auto impacts = analytic::run_impacts(model, map.map().motions(), start, 3);
  ASSERT_EQ(impacts.size(), 3u);
  double previous = start.t_s;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(impacts[k].status, analytic::PlanarStatus::kImpact);
    const int edge = impacts[k].edge == Edge::kRight ? 0 : 1;
    EXPECT_EQ(edge, (k + 1) % 2);  // left, right, left
    EXPECT_NEAR(impacts[k].state.t_s - previous, exact.orbit->flight_after_s[1 - edge], 1e-9);
    const analytic::EdgePose pose =
        analytic::edge_pose(model.geometry, map.map().motions(), impacts[k].edge, impacts[k].state.t_s);
    const double along = (impacts[k].state.position - 0.03 * pose.normal - pose.pivot).dot(pose.direction);
    EXPECT_NEAR(along, exact.orbit->position_m[edge], 1e-9);
    previous = impacts[k].state.t_s;
  }
  // Several percent from B~'s contact point (0.658 m from the pivot at 0.70 m from the vertex).
  EXPECT_GT(std::abs(exact.orbit->position_m[0] / 0.658 - 1.0), 0.01);

  // A cell settled on the exact orbit is on it against the exact figures, not against B~'s.
  CellResult cell;
  cell.verdict = "stabilised";
  for (int edge = 0; edge < 2; ++edge) {
    cell.steady.flight_after_mean_s[edge] = exact.orbit->flight_after_s[edge];
    cell.steady.position_mean_m[edge] = exact.orbit->position_m[edge];
    cell.steady.phase_mean_rad[edge] = exact.orbit->phase_rad[edge];
    cell.steady.predicted_flight_after_s[edge] = orbit.kinematics.flight_right_s;
    cell.steady.predicted_position_m[edge] = 0.658;
    cell.steady.predicted_phase_rad[edge] = edge == 0 ? orbit.phase_right_rad : orbit.phase_left_rad;
  }
  EXPECT_EQ(simulated_class(cell, *exact.orbit, 0.01), "on-orbit");
  EXPECT_EQ(simulated_class(cell, 0.01), "other-orbit");
}

// Between the cells the region follows the sweep's derivations.
TEST(ExactPrediction, PointsBetweenCellsFollowTheDerivations) {
  Derivations derive;
  derive.omega_for_impact_distance_m = 0.7;
  derive.lever_exact_pivots = true;
  const OrbitPoint p = follow_derivations(derive, period_one(AnalyticModel::kPlanar),
                                          point(35, 0.5, 12, NAN, 0.10, 0.03));
  EXPECT_DOUBLE_EQ(p.pivot_separation_m, 2 * 0.03 * std::cos(deg_to_rad(35)));
  EXPECT_DOUBLE_EQ(p.omega_radps, omega_for_impact_distance(deg_to_rad(35), kG, 1, 0.7));
  // No frequency, no exact verdict (the exact model is not frequency-free).
  EXPECT_FALSE(predict(period_one(AnalyticModel::kPlanar), point(35, 0.5, 12, NAN, 0.1, 0.03)).exists);
}

}  // namespace
}  // namespace wiper::sweep
