// WiperMapPlant (plants.h): Wiper on the rotational map B~. The flight
// (6.2)-(6.5) does not depend on the arms, so each impact instant is known as
// soon as the previous impact is; when a tick reaches it, the impact rule
// (6.59) takes the arm's angle and rate from the command in force then.

#include <cmath>

#include "analytic/motion.h"
#include "analytic/planar_model.h"
#include "analytic/planar_projection.h"
#include "analytic/plants.h"
#include "analytic/wedge_map.h"
#include "core/parameter_error.h"

namespace wiper::analytic {

WiperMapPlant::WiperMapPlant(const WiperMapPlantConfig& config)
    : config_(config), t_(config.start.t_s), state_(config.start) {
  config_.model.validate();
  require_positive("start.Vn", config.start.Vn, "m/s (scaled)");
  require_positive("start.R", config.start.R, "m (scaled)");
  require_positive("arm_length_m", config.arm_length_m, "m");
  schedule_next_impact();
}

void WiperMapPlant::schedule_next_impact() {
  const WedgeFlight flight = wedge_flight(config_.model, state_.Vr, state_.Vn, state_.R);
  if (flight.status != MapStatus::kOk) {
    lost_reason_ = std::string("the puck left the rotational map's domain after the impact at t = ") +
                   std::to_string(state_.t_s) + " s: " + to_string(flight.status);
    return;
  }
  if (flight.R_next * std::cos(config_.model.theta_rad) > config_.arm_length_m) {
    lost_reason_ = "the puck flew over the end of the " + std::string(to_string(other(state_.edge))) +
                   " arm";
    return;
  }
  next_impact_s_ = state_.t_s + flight.time_s;
}

PlantConstants WiperMapPlant::nominal_constants() const {
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.arm_count = 2;
  constants.g_mps2 = config_.model.g_mps2;
  constants.restitution = config_.model.restitution;
  constants.theta_rad = config_.model.theta_rad;
  constants.arm_length_m = config_.arm_length_m;
  constants.arm_min = {config_.arm_min_rad, config_.arm_min_rad};
  constants.arm_max = {config_.arm_max_rad, config_.arm_max_rad};
  return constants;
}

ArmMeasurement WiperMapPlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = t_;
  measurement.arm_count = 2;
  for (int i = 0; i < 2; ++i) measurement.arms[i] = {arms_[i].position, arms_[i].velocity};
  return measurement;
}

PlantStatus WiperMapPlant::advance(double t_end_s, const ArmCommand& command,
                                   std::vector<TrueImpact>& impacts) {
  if (!lost_reason_.empty()) return PlantStatus::kLost;
  const double t0 = t_;
  const QuadraticMotion right(t0, command.arms[0].position, command.arms[0].velocity,
                              command.arms[0].acceleration);
  const QuadraticMotion left(t0, command.arms[1].position, command.arms[1].velocity,
                             command.arms[1].acceleration);
  const EdgeMotions motions{&right, &left};
  // Flights shrinking toward zero (the puck settling into the vertex, a Zeno
  // sequence) would never leave this loop: that many impacts in one tick is
  // the puck at rest between the arms, and the map's domain ends there.
  constexpr int kMaxImpactsPerTick = 100;
  int impacts_this_tick = 0;
  while (next_impact_s_ <= t_end_s) {
    if (++impacts_this_tick > kMaxImpactsPerTick) {
      lost_reason_ = "the puck chattered to rest between the arms (more than " +
                     std::to_string(kMaxImpactsPerTick) + " impacts within one tick at t = " +
                     std::to_string(t0) + " s)";
      break;
    }
    const MapStep step = step_rotational_map(config_.model, motions, state_);
    const MotionSample arm = motions.of(step.next.edge).at(step.next.t_s);
    const WedgeFlight flight = wedge_flight(config_.model, state_.Vr, state_.Vn, state_.R);
    const double sin_theta = std::sin(config_.model.theta_rad), cos_theta = std::cos(config_.model.theta_rad);
    impacts.push_back({step.next.t_s, index_of(step.next.edge), step.next.R * cos_theta,
                       -flight.Vn_before * sin_theta, step.next.Vn * sin_theta, arm.position,
                       arm.velocity});
    if (step.status != MapStatus::kOk) {
      lost_reason_ = std::string("the puck did not leave the ") + to_string(step.next.edge) +
                     " arm at t = " + std::to_string(step.next.t_s) + " s: " + to_string(step.status);
      break;
    }
    state_ = step.next;
    schedule_next_impact();
    if (!lost_reason_.empty()) break;
  }
  for (int i = 0; i < 2; ++i) {
    const MotionSample s = (i == 0 ? right : left).at(t_end_s);
    arms_[i] = {s.position, s.velocity, s.acceleration};
  }
  t_ = t_end_s;
  return lost_reason_.empty() ? PlantStatus::kRunning : PlantStatus::kLost;
}

// The map knows the wedge only at rest, with its vertex at the origin (d = 0,
// a point puck): the puck is placed there and flown to now.
PlantSnapshot WiperMapPlant::snapshot() const {
  PlanarModel planar;
  planar.geometry.theta_rad = config_.model.theta_rad;
  planar.geometry.pivot_separation_m = 0.0;
  planar.geometry.edge_length_m = config_.arm_length_m;
  planar.restitution = config_.model.restitution;
  planar.g_mps2 = config_.model.g_mps2;
  const FixedMotion at_rest;
  const EdgeMotions wedge{&at_rest, &at_rest};
  return wedge_snapshot(t_, ballistic(planar, to_planar_state(planar.geometry, wedge, state_), t_), arms_);
}

}  // namespace wiper::analytic
