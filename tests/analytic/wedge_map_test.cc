#include "analytic/wedge_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"

namespace wiper::analytic {
namespace {

// The flight (6.2)/(6.5) against a direct integration of the parabola in the
// plane: the puck leaves the right edge and must land on the left one.
TEST(WedgeFlight, MatchesTheParabolaInTheFixedWedge) {
  WedgeModel model;
  model.theta_rad = deg_to_rad(35.0);
  model.restitution = 0.6;
  const double th = model.theta_rad, g = model.g_mps2;
  const double Vr = 0.3, Vn = 1.7, R = 0.5;
  const WedgeFlight flight = wedge_flight(model, Vr, Vn, R);
  ASSERT_EQ(flight.status, MapStatus::kOk);
  // Physical start: on the right edge, direction (sin, cos), inward normal (-cos, sin).
  const double px = R * std::cos(th) * std::sin(th), py = R * std::cos(th) * std::cos(th);
  const double vr = Vr * std::cos(th), vn = Vn * std::sin(th);
  const double vx = vr * std::sin(th) - vn * std::cos(th), vy = vr * std::cos(th) + vn * std::sin(th);
  const double t = flight.time_s;
  const double x = px + vx * t, y = py + vy * t - 0.5 * g * t * t;
  // On the left edge: (x, y) . (cos, sin) = 0, at distance R_next cos(theta).
  EXPECT_NEAR(x * std::cos(th) + y * std::sin(th), 0.0, 1e-12);
  EXPECT_NEAR(-x * std::sin(th) + y * std::cos(th), flight.R_next * std::cos(th), 1e-12);
  const double ux = vx, uy = vy - g * t;
  EXPECT_NEAR((-ux * std::sin(th) + uy * std::cos(th)) / std::cos(th), flight.Vr_before, 1e-12);
  EXPECT_NEAR((ux * std::cos(th) + uy * std::sin(th)) / std::sin(th), -flight.Vn_before, 1e-12);
}

TEST(WedgeFlight, ReportsAFallBackOntoTheSameEdge) {
  WedgeModel model;
  // Almost no normal velocity, far up the edge: the puck slides back down its edge.
  const WedgeFlight flight = wedge_flight(model, 0.0, 0.01, 1.0);
  EXPECT_EQ(flight.status, MapStatus::kSameEdge);
}

// At mu = 0 and mu_dot = 0 the rotational map reduces to the unactuated B.
TEST(RotationalMap, ReducesToTheLinearMapAtRest) {
  WedgeModel model;
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  const WedgeMapState start{0.0, Edge::kRight, 0.2, 1.5, 0.6};
  const MapStep a = step_linear_map(model, motions, start);
  const MapStep b = step_rotational_map(model, motions, start);
  ASSERT_EQ(a.status, MapStatus::kOk);
  ASSERT_EQ(b.status, MapStatus::kOk);
  EXPECT_DOUBLE_EQ(a.next.Vr, b.next.Vr);
  EXPECT_DOUBLE_EQ(a.next.Vn, b.next.Vn);
  EXPECT_DOUBLE_EQ(a.next.R, b.next.R);
  EXPECT_EQ(a.next.edge, Edge::kLeft);
}

// Elastic and unactuated: energy (6.4) is conserved by every step of B.
TEST(LinearMap, ConservesEnergyWhenElasticAndAtRest) {
  WedgeModel model;
  model.restitution = 1.0;
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  WedgeMapState state{0.0, Edge::kRight, 0.1, 1.2, 0.5};
  const double energy = wedge_energy(model, state.Vr, state.Vn, state.R);
  for (int k = 0; k < 100; ++k) {
    const MapStep step = step_linear_map(model, motions, state);
    ASSERT_EQ(step.status, MapStatus::kOk) << "step " << k;
    state = step.next;
  }
  EXPECT_NEAR(wedge_energy(model, state.Vr, state.Vn, state.R), energy, 1e-12 * energy);
}

}  // namespace
}  // namespace wiper::analytic
