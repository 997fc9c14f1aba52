// PlanarPlant (plants.h): the exact planar model behind the Plant interface.
// Within one tick each arm follows its command's quadratic exactly; the next
// event is searched only up to the tick's end, because the next tick's command
// may move the arms differently.

#include <cmath>

#include "analytic/planar_dynamics.h"
#include "analytic/plants.h"
#include "core/parameter_error.h"

namespace wiper::analytic {

PlanarPlant::PlanarPlant(const PlanarPlantConfig& config)
    : config_(config), t_(config.start.t_s), state_(config.start) {
  config_.model.validate();
  for (int i = 0; i < 2; ++i) {
    const ArmSample& a = config.arms[static_cast<std::size_t>(i)];
    require_in_range(i == 0 ? "arms.right" : "arms.left", a.position, config.arm_min_rad, config.arm_max_rad,
                     Bound::kClosed, Bound::kClosed, "rad");
    arms_[i] = {a.position, a.velocity, 0.0};
  }
  velocity_before_ = state_.velocity;
}

PlantConstants PlanarPlant::nominal_constants() const {
  const PlanarGeometry& g = config_.model.geometry;
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.arm_count = 2;
  constants.g_mps2 = config_.model.g_mps2;
  constants.restitution = config_.model.restitution;
  constants.theta_rad = g.theta_rad;
  constants.pivot_separation_m = g.pivot_separation_m;
  constants.arm_length_m = g.edge_length_m;
  constants.arm_min = {config_.arm_min_rad, config_.arm_min_rad};
  constants.arm_max = {config_.arm_max_rad, config_.arm_max_rad};
  return constants;
}

ArmMeasurement PlanarPlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = t_;
  measurement.arm_count = 2;
  for (int i = 0; i < 2; ++i) measurement.arms[static_cast<std::size_t>(i)] = {arms_[i].position, arms_[i].velocity};
  return measurement;
}

PlantStatus PlanarPlant::advance(double t_end_s, const ArmCommand& command,
                                 std::vector<TrueImpact>& impacts) {
  if (!lost_reason_.empty()) return PlantStatus::kLost;
  const QuadraticMotion right(t_, command.arms[0].position, command.arms[0].velocity,
                              command.arms[0].acceleration);
  const QuadraticMotion left(t_, command.arms[1].position, command.arms[1].velocity,
                             command.arms[1].acceleration);
  const EdgeMotions motions{&right, &left};
  // The flight so far, restarted at the tick: the same parabola (5.1).
  PlanarState now = ballistic(config_.model, state_, t_);
  for (;;) {
    PlanarSearch search;
    search.max_horizon_s = t_end_s - now.t_s;
    if (!(search.max_horizon_s > 0.0)) break;
    const PlanarEvent event = next_impact(config_.model, motions, now, search);
    if (event.status == PlanarStatus::kImpact && event.state.t_s <= t_end_s) {
      const Edge edge = event.edge;
      const EdgePose pose = edge_pose(config_.model.geometry, motions, edge, event.state.t_s);
      const Eigen::Vector2d contact =
          event.state.position - config_.model.geometry.puck_radius_m * pose.normal;
      const Eigen::Vector2d arm_velocity = pose.point_velocity(contact);
      const MotionSample arm = motions.of(edge).at(event.state.t_s);
      impacts.push_back({event.state.t_s, index_of(edge), (contact - pose.pivot).dot(pose.direction),
                         (event.velocity_before - arm_velocity).dot(pose.normal),
                         (event.state.velocity - arm_velocity).dot(pose.normal), arm.position,
                         arm.velocity});
      records_.push_back(impact_record(impacts.back(), event.state.position, event.velocity_before, event.state.velocity));
      state_ = event.state;
      velocity_before_ = event.velocity_before;
      now = state_;
      continue;
    }
    // No impact in this tick: a loss only if it happens inside the tick (the
    // horizon itself ends every other search at t_end).
    if (event.status != PlanarStatus::kImpact && event.state.t_s < t_end_s - 1e-12) {
      lost_reason_ = std::string("the puck ") + event.reason + " at t = " + std::to_string(event.state.t_s) + " s";
    }
    break;
  }
  for (int i = 0; i < 2; ++i) {
    const MotionSample s = (i == 0 ? right : left).at(t_end_s);
    arms_[i] = {s.position, s.velocity, s.acceleration};
  }
  t_ = t_end_s;
  return lost_reason_.empty() ? PlantStatus::kRunning : PlantStatus::kLost;
}

PlantSnapshot wedge_snapshot(double t_s, const PlanarState& now, const ArmSetpoint (&arms)[2]) {
  PlantSnapshot snapshot;
  snapshot.t_s = t_s;
  snapshot.x_m = now.position.x();
  snapshot.y_m = now.position.y();
  snapshot.vx_mps = now.velocity.x();
  snapshot.vy_mps = now.velocity.y();
  snapshot.arm_count = 2;
  snapshot.arm_position = {arms[0].position, arms[1].position};
  return snapshot;
}

PlantSnapshot PlanarPlant::snapshot() const {
  return wedge_snapshot(t_, ballistic(config_.model, state_, t_), arms_);
}

}  // namespace wiper::analytic
