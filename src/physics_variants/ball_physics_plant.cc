#include "physics_variants/ball_physics_plant.h"

#include <cmath>

#include "core/parameter_error.h"

namespace wiper::physics_variants {

namespace {
const BallPhysicsConfig& validated(const BallPhysicsConfig& config) {
  config.validate();
  return config;
}

}  // namespace

PlateWorldModel ball_world_model(const BallPhysicsConfig& c) {
  PlateWorldModel m;
  m.mode = c.mode;
  m.timing = c.timing;
  m.step_s = c.step_s;
  m.gravity_mps2 = {0, -c.g_mps2, 0};
  m.shape = ObjectShape::kSphere;
  m.object_mass_kg = c.ball.mass_kg;
  m.object_radius_m = c.ball.radius_m;
  m.planar = false;  // the ball keeps to the vertical axis...
  m.spins = false;   // ...and normal impacts never turn it
  m.plate_count = 1;
  PlateAxisSpec& paddle = m.plates[0];
  paddle.axis = 1;
  paddle.along_min_m = -c.paddle.length_m / 2;
  paddle.along_max_m = c.paddle.length_m / 2;
  paddle.width_m = c.paddle.width_m;
  paddle.depth_m = c.paddle.height_m;
  paddle.mass_kg = c.paddle.mass_kg;
  m.motor = c.motor;
  m.contact.restitution = c.restitution;
  m.contact.friction = 0.0;
  return m;
}

BallPhysicsPlant::BallPhysicsPlant(const BallPhysicsConfig& config)
    : config_(validated(config)),
      world_(ball_world_model(config_), config_.t0_s,
             ObjectState{{0.0, config_.ball_height_m}, {0.0, config_.ball_velocity_mps}, 0.0},
             {config_.paddle_start, ArmSample{}}) {}

PlantConstants BallPhysicsPlant::nominal_constants() const {
  PlantConstants constants;
  constants.kind = PlantKind::kBall;
  constants.arm_count = 1;
  constants.g_mps2 = config_.g_mps2;
  constants.restitution = config_.restitution;
  constants.theta_rad = 0.0;
  constants.pivot_separation_m = 0.0;
  constants.arm_length_m = config_.paddle.length_m;
  constants.arm_min = {config_.paddle_min_m, config_.paddle_min_m};
  constants.arm_max = {config_.paddle_max_m, config_.paddle_max_m};
  constants.tick_s = config_.step_s;
  return constants;
}

ArmMeasurement BallPhysicsPlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = world_.time_s();
  measurement.arm_count = 1;
  measurement.arms[0] = world_.plate(0);
  return measurement;
}

PlantSnapshot BallPhysicsPlant::snapshot() const {
  const ObjectState b = world_.object();
  PlantSnapshot snapshot;
  snapshot.t_s = world_.time_s();
  snapshot.x_m = 0.0;
  snapshot.y_m = b.position.y();
  snapshot.vy_mps = b.velocity.y();
  snapshot.arm_count = 1;
  snapshot.arm_position = {world_.plate(0).position, std::nan("")};
  return snapshot;
}

PlantStatus BallPhysicsPlant::advance(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts) {
  const double t0 = world_.time_s();
  const long steps = whole_steps(t0, t_end_s, config_.step_s);
  std::vector<ImpactRecord> fresh;
  for (long k = 0; k < steps && lost_reason_.empty(); ++k) {
    world_.step(command, t0, fresh);
    check_lost();
  }
  for (ImpactRecord& impact : fresh) {
    // As BallPlant: the impact's position is the paddle's height then.
    impact.truth.contact_position = impact.truth.arm_position;
    impacts.push_back(impact.truth);
    records_.push_back(impact);
  }
  return lost_reason_.empty() ? PlantStatus::kRunning : PlantStatus::kLost;
}

void BallPhysicsPlant::check_lost() {
  const ObjectState b = world_.object();
  // The reason's time, built only when the object is lost (this runs every step).
  const auto when = [this] { return " at t = " + std::to_string(world_.time_s()) + " s"; };
  const double above = b.position.y() - world_.plate(0).position;
  if (!b.position.allFinite() || !b.velocity.allFinite())
    lost_reason_ = "the ball's state became non-finite" + when();
  else if (above < 0)
    lost_reason_ = "the ball tunnelled through the paddle" + when();
  else if (above > config_.escape_height_m)
    lost_reason_ = "the ball flew away, higher than " + format_number(config_.escape_height_m) +
                   " m above the paddle" + when();
}

std::unique_ptr<Plant> make_ball_physics_plant(const BallPhysicsConfig& config) {
  return std::make_unique<BallPhysicsPlant>(config);
}

}  // namespace wiper::physics_variants
