#include "analytic/planar_projection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <sstream>

#include "analytic/planar_dynamics.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

PlanarModel make_model(double theta_deg, double d, double r, double L, double e) {
  PlanarModel model;
  model.geometry = {deg_to_rad(theta_deg), d, L, r};
  model.restitution = e;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  return model;
}

// O is one radius from both nominal arm lines, on the inner side.
TEST(PlanarProjection, VirtualVertexIsOneRadiusFromBothArms) {
  const PlanarGeometry geometry = make_model(35.0, 0.10, 0.02, 0.6, 0.7).geometry;
  const Eigen::Vector2d O = virtual_vertex(geometry);
  for (const Edge edge : {Edge::kRight, Edge::kLeft}) {
    const EdgePose pose = nominal_pose(geometry, edge);
    EXPECT_NEAR((O - pose.pivot).dot(pose.normal), 0.02, 1e-15) << to_string(edge);
  }
}

// Forward(inverse(x)) = x on a rotated arm, and the placed centre is on the
// actual arm's centre line (one radius from the arm, the arm as it is at t).
TEST(PlanarProjection, RoundTripOnARotatedArm) {
  const PlanarGeometry geometry = make_model(40.0, 0.10, 0.02, 0.8, 0.7).geometry;
  const SinusoidalMotion right(deg_to_rad(5.0), 3.0, 0.4), left(deg_to_rad(-3.0), 3.0, 1.0);
  const EdgeMotions motions{&right, &left};
  for (const Edge edge : {Edge::kRight, Edge::kLeft}) {
    const WedgeMapState map{0.3, edge, -0.4, 2.1, 0.7};
    const PlanarState planar = to_planar_state(geometry, motions, map);
    const EdgePose actual = edge_pose(geometry, motions, edge, map.t_s);
    EXPECT_NEAR((planar.position - actual.pivot).dot(actual.normal), 0.02, 1e-14);
    const WedgeMapState back = to_map_state(geometry, planar, edge);
    EXPECT_EQ(back.edge, edge);
    EXPECT_DOUBLE_EQ(back.t_s, map.t_s);
    EXPECT_NEAR(back.Vr, map.Vr, 1e-14);
    EXPECT_NEAR(back.Vn, map.Vn, 1e-14);
    EXPECT_NEAR(back.R, map.R, 1e-14);
  }
}

double relative(double a, double b, double scale) { return std::abs(a - b) / scale; }

// With the arms at rest the small-amplitude assumption is no assumption: the
// planar model's impact (r = 0, d = 0) must be the maps' step, to rounding.
TEST(PlanarProjection, FixedArmImpactEqualsTheMapStep) {
  const PlanarModel model = make_model(40.0, 0.0, 0.0, 5.0, 0.6);
  const WedgeModel wedge = wedge_model_of(model);
  FixedMotion rest;
  const EdgeMotions motions{&rest, &rest};
  for (const WedgeMapState& start : {WedgeMapState{0.0, Edge::kRight, 0.2, 1.5, 0.6},
                                     WedgeMapState{1.0, Edge::kLeft, -0.5, 2.5, 1.2}}) {
    const PlanarEvent event =
        next_impact(model, motions, to_planar_state(model.geometry, motions, start));
    ASSERT_EQ(event.status, PlanarStatus::kImpact) << event.reason;
    const WedgeMapState planar = to_map_state(model.geometry, event.state, event.edge);
    for (const MapStep& map : {step_linear_map(wedge, motions, start),
                               step_rotational_map(wedge, motions, start)}) {
      ASSERT_EQ(map.status, MapStatus::kOk);
      EXPECT_EQ(event.edge, map.next.edge);
      const double speed = std::hypot(map.next.Vr, map.next.Vn);
      EXPECT_LT(relative(planar.t_s - start.t_s, map.next.t_s - start.t_s,
                         map.next.t_s - start.t_s), 1e-10);
      EXPECT_LT(relative(planar.Vr, map.next.Vr, speed), 1e-10);
      EXPECT_LT(relative(planar.Vn, map.next.Vn, speed), 1e-10);
      EXPECT_LT(relative(planar.R, map.next.R, map.next.R), 1e-10);
    }
  }
}

struct OneStepError {
  double t = 0, R = 0, Vr = 0, Vn = 0;  // |exact - map|, relative (see one_step_error)
  double Vr_effect = 0, Vn_effect = 0;  // |map(A) - map(0)|: the actuation's own effect
};

// One step of the exact model and of B~ (6.60) from the same state, with the
// arms on sinusoids of amplitude A (mu_l = -mu_r: the same intrinsic motion at
// alternate impacts). Relative errors: t over the flight time, R over R, both
// velocities over the map's |Vn|.
OneStepError one_step_error(double amplitude_rad) {
  const PlanarModel model = make_model(40.0, 0.0, 0.0, 3.0, 0.9);
  const WedgeModel wedge = wedge_model_of(model);
  const double omega = 1.1 * kPi, phase = 0.7, g = model.g_mps2;  // mu(0) = A sin 0.7
  const double a2 = wedge.alpha() * wedge.alpha();
  // The period-one orbit of Section 6.4 (flight time pi / omega, Vr = 0).
  const double Vn_star = (1 + a2) / a2 * kPi * g / (2 * omega);
  const double R_star = (1 + a2) / (4 * a2) * (kPi / omega) * (kPi / omega) * g;
  const SinusoidalMotion right(amplitude_rad, omega, phase), left(-amplitude_rad, omega, phase);
  const EdgeMotions motions{&right, &left};
  FixedMotion rest;
  const WedgeMapState start{0.0, Edge::kRight, 0.0, Vn_star, R_star};
  const MapStep map = step_rotational_map(wedge, motions, start);
  const MapStep unactuated = step_rotational_map(wedge, EdgeMotions{&rest, &rest}, start);
  const PlanarEvent event =
      next_impact(model, motions, to_planar_state(model.geometry, motions, start));
  EXPECT_EQ(map.status, MapStatus::kOk);
  EXPECT_EQ(event.status, PlanarStatus::kImpact) << event.reason;
  EXPECT_EQ(event.edge, Edge::kLeft);
  const WedgeMapState exact = to_map_state(model.geometry, event.state, event.edge);
  const double flight = map.next.t_s - start.t_s, speed = std::abs(map.next.Vn);
  return {relative(exact.t_s, map.next.t_s, flight), relative(exact.R, map.next.R, map.next.R),
          relative(exact.Vr, map.next.Vr, speed), relative(exact.Vn, map.next.Vn, speed),
          relative(map.next.Vr, unactuated.next.Vr, speed),
          relative(map.next.Vn, unactuated.next.Vn, speed)};
}

// The rotational map is the small-amplitude limit of the exact model: its
// one-step error must shrink with A, to first order (the arm's displacement,
// which the map neglects, is A R). The Vn error has a second-order term of the
// opposite sign that cancels the first near A = 3 deg, so its halvings are
// asserted from A = 1 deg down, where the first order dominates; t, R and Vr
// are monotone over the whole range.
TEST(PlanarProjection, RotationalMapIsTheSmallAmplitudeLimit) {
  const std::array<double, 6> amplitudes_deg{4.0, 2.0, 1.0, 0.5, 0.25, 0.125};
  std::array<OneStepError, 6> errors;
  std::ostringstream table;
  table << "A_deg  err_t  err_R  err_Vr  err_Vn  map_effect_Vr  map_effect_Vn\n";
  for (std::size_t i = 0; i < amplitudes_deg.size(); ++i) {
    const OneStepError& err = errors[i] = one_step_error(deg_to_rad(amplitudes_deg[i]));
    table << amplitudes_deg[i] << "  " << err.t << "  " << err.R << "  " << err.Vr << "  "
          << err.Vn << "  " << err.Vr_effect << "  " << err.Vn_effect << "\n";
  }
  std::cout << table.str();
  RecordProperty("one_step_errors", table.str());
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const OneStepError& big = errors[i - 1];
    const OneStepError& small = errors[i];
    const std::string halving = "halving to A = " + std::to_string(amplitudes_deg[i]) + " deg";
    EXPECT_GT(big.t / small.t, 1.5) << halving;
    EXPECT_GT(big.R / small.R, 1.5) << halving;
    EXPECT_GT(big.Vr / small.Vr, 1.5) << halving;
    if (amplitudes_deg[i - 1] <= 1.0) {
      EXPECT_GT(big.Vn / small.Vn, 1.5) << halving;
    }
  }
  // Linear, not faster: the last halving divides every error by about 2.
  const OneStepError& a = errors[errors.size() - 2];
  const OneStepError& b = errors.back();
  for (const double ratio : {a.t / b.t, a.R / b.R, a.Vr / b.Vr, a.Vn / b.Vn}) {
    EXPECT_NEAR(ratio, 2.0, 0.15);
  }
  // The map does capture the actuation: its error is a fraction of the effect
  // of the arms' motion on the velocities. (Turning the exact model's arms the
  // wrong way, mu -> -mu, makes the error 1.6 (Vr) to 1.9 (Vn) times that effect.)
  for (std::size_t i = 2; i < errors.size(); ++i) {
    EXPECT_LT(errors[i].Vn, 0.25 * errors[i].Vn_effect) << amplitudes_deg[i] << " deg";
    EXPECT_LT(errors[i].Vr, 0.5 * errors[i].Vr_effect) << amplitudes_deg[i] << " deg";
  }
}

}  // namespace
}  // namespace wiper::analytic
