#include "analysis/compare/return_map_shots.h"

#include "analytic/planar_dynamics.h"
#include "analytic/planar_projection.h"

namespace wiper::compare {

namespace {

analytic::PlanarState start_of(const ShotContext& c, const Eigen::Vector4d& x) {
  const analytic::WedgeMapState state = c.coordinates->state(x, c.edge, c.t_near_s);
  return analytic::to_planar_state(c.planar.geometry, c.motions, state);
}

ShotResult image_of(const ShotContext& c, const analytic::PlanarState& after, Edge hit) {
  ShotResult r;
  if (hit == c.edge) {
    r.reason = std::string("the puck fell back on the ") + to_string(hit) + " arm";
    return r;
  }
  r.ok = true;
  r.x = c.coordinates->of(after, hit);
  return r;
}

ShotResult run_physics_shot(const ShotContext& c, const Eigen::Vector4d& x) {
  const analytic::PlanarState start = start_of(c, x);
  const CommandLog& log = *c.log;
  ShotResult r;
  std::size_t tick = log.tick_at(start.t_s) + 1;
  if (!(start.t_s >= log.first_s()) || tick >= log.size()) {
    r.reason = "the shot starts outside the recorded commands";
    return r;
  }
  physics::PhysicsPlantConfig config = c.plant;
  config.t0_s = log.start_of(tick);
  const analytic::PlanarState flown = analytic::ballistic(c.planar, start, config.t0_s);
  config.puck = {flown.position, flown.velocity, c.spin_radps};
  for (std::size_t i = 0; i < 2; ++i) {
    const analytic::MotionSample arm = c.motions.of(static_cast<Edge>(i)).at(config.t0_s);
    config.arms[i] = {arm.position, arm.velocity};
  }
  physics::PhysicsPlant plant(config);
  std::vector<TrueImpact> impacts;
  while (plant.impact_records().empty()) {
    if (tick + 1 >= log.size()) {
      r.reason = "the shot ran past the recorded commands";
      return r;
    }
    if (plant.advance(log.start_of(tick + 1), log.command(tick), impacts) != PlantStatus::kRunning) {
      r.reason = plant.lost_reason();
      return r;
    }
    ++tick;
  }
  const ImpactRecord& hit = plant.impact_records().front();
  return image_of(c, {hit.truth.t_s, hit.after.position, hit.after.velocity, std::nullopt},
                  static_cast<Edge>(hit.truth.arm));
}

ShotResult run_planar_shot(const ShotContext& c, const Eigen::Vector4d& x) {
  const analytic::PlanarEvent event = analytic::next_impact(c.planar, c.motions, start_of(c, x));
  if (event.status != analytic::PlanarStatus::kImpact) return {false, event.reason, Eigen::Vector4d::Zero()};
  return image_of(c, event.state, event.edge);
}

}  // namespace

ReturnMapShot physics_shot(const ShotContext& context) {
  return [context](const Eigen::Vector4d& x) { return run_physics_shot(context, x); };
}

ReturnMapShot planar_shot(const ShotContext& context) {
  return [context](const Eigen::Vector4d& x) { return run_planar_shot(context, x); };
}

}  // namespace wiper::compare
