// The exact planar model's stability intervals (planar_region.h).

#include "analytic/planar_region.h"

#include <gtest/gtest.h>

#include "analytic/planar_projection.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

constexpr double kOmega = 1.1 * kPi;

PlanarModel point_puck(double theta_deg, double e) {
  PlanarModel model;
  model.geometry.theta_rad = deg_to_rad(theta_deg);
  model.geometry.pivot_separation_m = 0.0;
  model.geometry.puck_radius_m = 0.0;
  model.geometry.edge_length_m = 100.0;
  model.restitution = e;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  return model;
}

// The scan's edges are where the exact spectral radius crosses 1: just inside
// each edge the exact orbit is stable, just outside it is not.
TEST(PlanarRegion, EdgesAreWhereTheExactSpectralRadiusCrossesOne) {
  const PlanarModel model = point_puck(40.0, 0.7);
  PlanarScanSettings settings;
  settings.max_amplitude = deg_to_rad(30.0);
  const AmplitudeScan scan = planar_stable_amplitudes(model, {1, 1}, settings, kOmega);
  ASSERT_EQ(scan.stable.size(), 1u);
  const AmplitudeInterval interval = scan.stable.front();
  for (const double edge : {interval.low, interval.high}) {
    const double inside = edge == interval.low ? edge * 1.001 : edge * 0.999;
    const double outside = edge == interval.low ? edge * 0.999 : edge * 1.001;
    const auto in = planar_verdict_at(model, {1, 1}, inside, kOmega, Eigen::Vector4d::Zero());
    const auto out = planar_verdict_at(model, {1, 1}, outside, kOmega, Eigen::Vector4d::Zero());
    ASSERT_TRUE(in.has_value());
    EXPECT_TRUE(in->stable) << rad_to_deg(inside);
    EXPECT_TRUE(!out || !out->stable) << rad_to_deg(outside);
  }
  // B~ at the same point: stable from 5.418 to 10.361 deg; the exact interval
  // lies above it at both ends (docs/theory-notes.md).
  const AmplitudeScan map =
      stable_amplitudes(wedge_model_of(model), Actuation::kRotational, {1, 1}, {}, kOmega);
  ASSERT_EQ(map.stable.size(), 1u);
  EXPECT_GT(interval.low, map.stable.front().low + deg_to_rad(0.05));
  EXPECT_GT(interval.high, map.stable.front().high + deg_to_rad(0.2));
  EXPECT_DOUBLE_EQ(scan.minimum_amplitude, map.minimum_amplitude);
}

}  // namespace
}  // namespace wiper::analytic
