// The stability map: cells classified by what the run did, compared with the
// analytic verdict, and the drawn region checked against the existing scan
// of Fig. 6.5 (two computations that must agree).
#include "analysis/sweep/stability_map.h"

#include <gtest/gtest.h>

#include "analytic/stability_region.h"
#include "core/units.h"

namespace wiper::sweep {
namespace {

CellResult settled(double flight, double position, double phase) {
  CellResult c;
  c.verdict = "stabilised";
  for (int edge = 0; edge < 2; ++edge) {
    c.steady.flight_after_mean_s[edge] = flight;
    c.steady.predicted_flight_after_s[edge] = 0.77;
    c.steady.position_mean_m[edge] = position;
    c.steady.predicted_position_m[edge] = 0.70;
    c.steady.phase_mean_rad[edge] = phase + edge * kPi;
    c.steady.predicted_phase_rad[edge] = 0.1 + edge * kPi;
  }
  return c;
}

TEST(StabilityMap, OnTheOrbitMeansItsFlightsPositionsAndPhases) {
  EXPECT_EQ(simulated_class(settled(0.77, 0.70, 0.1), 0.01), "on-orbit");
  EXPECT_EQ(simulated_class(settled(0.77, 0.70, 0.1 + 2 * kPi), 0.01), "on-orbit");  // phases wrap
  // Same period, another place and phase: another orbit (seen on B~ at 42 deg, 11 deg).
  EXPECT_EQ(simulated_class(settled(0.77, 0.7366, 0.23), 0.01), "other-orbit");
  EXPECT_EQ(simulated_class(settled(0.80, 0.70, 0.1), 0.01), "other-orbit");
  CellResult c = settled(0.77, 0.70, 0.1);
  c.verdict = "completed";
  EXPECT_EQ(simulated_class(c, 0.01), "not-settled");
  c.verdict = "lost";
  EXPECT_EQ(simulated_class(c, 0.01), "lost");
  CellResult no_prediction;
  no_prediction.verdict = "stabilised";
  EXPECT_EQ(simulated_class(no_prediction, 0.01), "on-orbit");
}

TEST(StabilityMap, RegionEdgesMatchTheAmplitudeScan) {
  MapSpec map;
  map.x_key = "plant.theta_deg";
  map.y_key = "controller.parameters.amplitude_deg";
  map.analytic = AnalyticRegion::kPeriodOne;
  const OrbitPoint base{deg_to_rad(40), 0.5, 2.539, deg_to_rad(12)};
  const auto region = analytic_region(map, base, 30, 40, 2, 25, 2, 120);
  ASSERT_EQ(region.size(), 2u);
  for (const RegionColumn& column : region) {
    analytic::WedgeModel model{deg_to_rad(column.x), 0.5, 2.539};
    const analytic::AmplitudeScan scan =
        analytic::stable_amplitudes(model, analytic::Actuation::kRotational, {1, 1});
    ASSERT_EQ(column.stable.size(), 1u) << column.x;
    ASSERT_FALSE(scan.stable.empty());
    EXPECT_NEAR(column.stable[0].first, rad_to_deg(scan.stable[0].low), 1e-3) << column.x;
    EXPECT_NEAR(column.stable[0].second, rad_to_deg(scan.stable[0].high), 1e-3) << column.x;
    EXPECT_NEAR(column.existence, rad_to_deg(scan.minimum_amplitude), 1e-3) << column.x;
  }
}

TEST(StabilityMap, AgreementCountsDisagreementsByKind) {
  std::vector<MapCell> cells(4);
  for (int i = 0; i < 4; ++i) {
    cells[i].index = i;
    cells[i].has_prediction = true;
  }
  cells[0].simulated = "on-orbit", cells[0].analytic = {true, 0.5, true}, cells[0].agrees = true;
  cells[1].simulated = "lost", cells[1].analytic = {true, 0.97, true}, cells[1].agrees = false;
  cells[2].simulated = "refused", cells[2].analytic = {false, NAN, false}, cells[2].agrees = true;
  cells[3].simulated = "on-orbit", cells[3].analytic = {true, 1.2, false}, cells[3].agrees = false;
  const auto summary = agreement_summary(cells);
  EXPECT_EQ(summary["compared"], 4);
  EXPECT_EQ(summary["agree"], 2);
  EXPECT_DOUBLE_EQ(summary["fraction"].get<double>(), 0.5);
  EXPECT_EQ(summary["disagreements_by_kind"]["analytic stable, simulated lost"], 1);
  EXPECT_EQ(summary["disagreements_by_kind"]["analytic unstable, simulated on-orbit"], 1);
  EXPECT_DOUBLE_EQ(summary["disagreements"][0]["spectral_radius"].get<double>(), 0.97);
}

}  // namespace
}  // namespace wiper::sweep
