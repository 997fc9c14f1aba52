#include "analytic/planar_dynamics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "analytic/planar_projection.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

constexpr double kTheta = deg_to_rad(40.0);

PlanarModel make_model(double d, double r, double L, double e) {
  PlanarModel model;
  model.geometry = {kTheta, d, L, r};
  model.restitution = e;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  return model;
}

// mu(t) = mu_ref + rate (t - t_ref): an arm turning at a known constant rate.
class RampMotion final : public Motion {
 public:
  RampMotion(double mu_ref, double rate, double t_ref) : mu_(mu_ref), rate_(rate), t_(t_ref) {}
  MotionSample at(double t_s) const override { return {mu_ + rate_ * (t_s - t_), rate_, 0.0}; }
  double sampling_step_s() const override { return 0.05; }

 private:
  double mu_, rate_, t_;
};

// Elastic, unactuated: nothing exchanges energy with the puck, so g y + |v|^2/2
// must be the same after every impact, with the pivots apart and a real disc.
TEST(PlanarDynamics, ConservesEnergyWhenElasticAndAtRest) {
  const PlanarModel model = make_model(0.10, 0.02, 1.0, 1.0);
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  // Near the period-one orbit with flight time T (Section 6.4), Vr perturbed.
  const double a2 = std::tan(kTheta) * std::tan(kTheta), T = 0.5, g = model.g_mps2;
  const WedgeMapState start{0.0, Edge::kRight, 0.05, (1 + a2) * g * T / (2 * a2),
                            (1 + a2) * g * T * T / (4 * a2)};
  const PlanarState planar = to_planar_state(model.geometry, motions, start);
  const double energy0 = planar_energy(model, planar);
  const std::vector<PlanarEvent> events = run_impacts(model, motions, planar, 50);
  ASSERT_EQ(events.size(), 50u);
  double worst = 0.0;
  for (const PlanarEvent& event : events) {
    ASSERT_EQ(event.status, PlanarStatus::kImpact) << event.reason;
    const Eigen::Vector2d& p = event.state.position;
    const double energy = g * p.y() + 0.5 * event.state.velocity.squaredNorm();
    worst = std::max(worst, std::abs(energy / energy0 - 1.0));
  }
  std::ostringstream drift;
  drift << worst;
  RecordProperty("max_relative_energy_drift", drift.str());
  std::cout << "max relative energy drift over 50 impacts: " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(events.back().state.t_s, 50 * 0.4);  // it really flew 50 times
}

// A puck arriving along the moving arm's normal: (5.2) gives the post-impact
// normal velocity (1 + e) u_n + e w, with u_n = s mu_dot the arm's normal speed
// at the contact point s from the pivot, and no tangential velocity.
void expect_moving_arm_law(Edge edge, double mu_dot, double e) {
  const PlanarModel model = make_model(0.10, 0.01, 0.6, e);
  const double t1 = 0.5, s = 0.3, w = 2.0, tau = 0.1;  // impact time, lever, speed, flight
  const RampMotion ramp(0.05, mu_dot, t1);
  FixedMotion rest;
  const EdgeMotions motions = edge == Edge::kRight ? EdgeMotions{&ramp, &rest}
                                                   : EdgeMotions{&rest, &ramp};
  const EdgePose pose = edge_pose(model.geometry, motions, edge, t1);
  const Eigen::Vector2d p1 = pose.pivot + s * pose.direction + 0.01 * pose.normal;
  const Eigen::Vector2d v1 = -w * pose.normal, gravity(0.0, -model.g_mps2);
  PlanarState start;  // the parabola through (t1, p1, v1), taken back by tau
  start.t_s = t1 - tau;
  start.velocity = v1 - tau * gravity;
  start.position = p1 - tau * start.velocity - 0.5 * tau * tau * gravity;
  const PlanarEvent event = next_impact(model, motions, start);
  ASSERT_EQ(event.status, PlanarStatus::kImpact) << event.reason;
  ASSERT_EQ(event.edge, edge);
  EXPECT_NEAR(event.state.t_s, t1, 1e-11);
  const double vn_after = (1.0 + e) * s * mu_dot + e * w;
  EXPECT_NEAR(event.state.velocity.dot(pose.normal), vn_after, 1e-9);
  EXPECT_NEAR(event.state.velocity.dot(pose.direction), 0.0, 1e-9);
  EXPECT_NEAR(event.velocity_before.dot(pose.normal), -w, 1e-9);
}

TEST(PlanarDynamics, MovingArmImpactFollowsNewtonsLaw) {
  expect_moving_arm_law(Edge::kRight, 0.8, 0.7);   // closing: a harder rebound
  expect_moving_arm_law(Edge::kLeft, 0.8, 0.7);
  expect_moving_arm_law(Edge::kLeft, -1.5, 0.5);   // opening: a softer one
  expect_moving_arm_law(Edge::kRight, -1.5, 0.0);  // plastic: leaves with the arm
}

// A puck dropped between separated pivots never meets an arm's face.
TEST(PlanarDynamics, PuckDroppedThroughTheGapIsLost) {
  const PlanarModel model = make_model(0.10, 0.005, 0.6, 0.7);
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  PlanarState start;
  start.position = {0.01, 0.3};
  const PlanarEvent event = next_impact(model, motions, start);
  EXPECT_EQ(event.status, PlanarStatus::kLost);
  EXPECT_NE(event.reason.find("gap"), std::string::npos) << event.reason;
  EXPECT_LT(event.state.position.y(), 0.0) << "lost only below the pivots";
  EXPECT_DOUBLE_EQ(event.state.position.x(), 0.01);  // it fell straight down
}

TEST(PlanarDynamics, PuckThrownOverAnArmsEndIsLost) {
  const PlanarModel model = make_model(0.10, 0.01, 0.5, 0.7);
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  PlanarState start;
  start.position = {0.0, 0.2};
  start.velocity = {3.0, 4.0};
  const PlanarEvent event = next_impact(model, motions, start);
  EXPECT_EQ(event.status, PlanarStatus::kLost);
  EXPECT_EQ(event.edge, Edge::kRight);
  EXPECT_NE(event.reason.find("end of the right arm"), std::string::npos) << event.reason;
  // The crossing is above the tip's height: the puck really passed over it.
  EXPECT_GT(event.state.position.y(), 0.5 * std::cos(kTheta));
}

TEST(PlanarDynamics, SearchEndsAtAFiniteHorizon) {
  const PlanarModel model = make_model(0.10, 0.01, 0.5, 0.7);
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  PlanarState start;
  start.position = {0.0, 0.3};
  start.velocity = {0.0, 5.0};  // straight up: back down only after ~4 s
  PlanarSearch search;
  search.max_horizon_s = 1.0;
  const PlanarEvent event = next_impact(model, motions, start, search);
  EXPECT_EQ(event.status, PlanarStatus::kLost);
  EXPECT_NE(event.reason.find("horizon"), std::string::npos) << event.reason;
  EXPECT_NEAR(event.state.t_s, 1.0, 1e-12);
  // With the default horizon the same throw comes back down the axis, between
  // the pivots, after its full flight.
  const PlanarEvent full = next_impact(model, motions, start);
  EXPECT_EQ(full.status, PlanarStatus::kLost);
  EXPECT_NE(full.reason.find("gap"), std::string::npos) << full.reason;
  EXPECT_GT(full.state.t_s, 2.0 * 5.0 / model.g_mps2);
}

// A disc of radius r dropped onto a fixed arm touches it when its centre is r
// from the arm's line: (x - d/2)(-cos) + y sin = r, reached at t = sqrt(2 (y0 - y)/g).
TEST(PlanarDynamics, DiscTouchesWhenItsCentreIsOneRadiusFromTheArm) {
  const double r = 0.03, d = 0.10, x = 0.2, y0 = 0.6;
  const PlanarModel model = make_model(d, r, 0.8, 0.7);
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  PlanarState start;
  start.position = {x, y0};
  const PlanarEvent event = next_impact(model, motions, start);
  ASSERT_EQ(event.status, PlanarStatus::kImpact) << event.reason;
  ASSERT_EQ(event.edge, Edge::kRight);
  const double y_contact = (r + (x - 0.5 * d) * std::cos(kTheta)) / std::sin(kTheta);
  EXPECT_NEAR(event.state.t_s, std::sqrt(2.0 * (y0 - y_contact) / model.g_mps2), 1e-12);
  const Eigen::Vector2d arm = event.state.position - Eigen::Vector2d(0.5 * d, 0.0);
  const Eigen::Vector2d along(std::sin(kTheta), std::cos(kTheta));
  const double distance = std::abs(arm.x() * along.y() - arm.y() * along.x());
  EXPECT_NEAR(distance, r, 1e-12);
  // A point puck from the same drop falls further before it hits.
  const PlanarEvent point = next_impact(make_model(d, 0.0, 0.8, 0.7), motions, start);
  EXPECT_GT(point.state.t_s, event.state.t_s + 1e-3);
}

// e = 0 on a fixed arm: the puck keeps no normal velocity and stays in contact.
TEST(PlanarDynamics, PlasticImpactOnAFixedArmSticks) {
  const PlanarModel model = make_model(0.10, 0.01, 0.8, 0.0);
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  PlanarState start;
  start.position = {0.2, 0.6};
  const std::vector<PlanarEvent> events = run_impacts(model, motions, start, 5);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].status, PlanarStatus::kImpact);
  EXPECT_EQ(events[1].status, PlanarStatus::kSticking) << events[1].reason;
}

}  // namespace
}  // namespace wiper::analytic
