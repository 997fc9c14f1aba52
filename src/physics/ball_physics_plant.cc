#include "physics/ball_physics_plant.h"

#include <cmath>

#include "core/parameter_error.h"

namespace wiper::physics {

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
    : RefiningPlant(RefiningWorld(ball_world_model((config.validate(), config)), config.t0_s,
                                  ObjectState{{0.0, config.ball_height_m}, {0.0, config.ball_velocity_mps}, 0.0},
                                  {config.paddle_start, ArmSample{}}),
                    SpinSense::kNone, true),
      config_(config) {}

PlantConstants BallPhysicsPlant::nominal_constants() const {
  return constants(PlantKind::kBall, config_.g_mps2, config_.restitution, 0.0, 0.0, config_.paddle.length_m,
                   config_.paddle_min_m, config_.paddle_max_m);
}

void BallPhysicsPlant::to_plant(ImpactRecord& impact) const {
  // As BallPlant: the impact's position is the paddle's height then.
  impact.truth.contact_position = impact.truth.arm_position;
}

std::string BallPhysicsPlant::lost(const RefiningWorld& world) const {
  const ObjectState b = world.object();
  // The reason's time, built only when the object is lost (this runs every step).
  const auto when = [&world] { return " at t = " + std::to_string(world.time_s()) + " s"; };
  const double above = b.position.y() - world.edge(0).position;
  if (!b.position.allFinite() || !b.velocity.allFinite()) return "the ball's state became non-finite" + when();
  if (above < 0) return "the ball tunnelled through the paddle" + when();
  if (above > config_.escape_height_m)
    return "the ball flew away, higher than " + format_number(config_.escape_height_m) + " m above the paddle" +
           when();
  return "";
}

std::unique_ptr<Plant> make_ball_physics_plant(const BallPhysicsConfig& config) {
  return std::make_unique<BallPhysicsPlant>(config);
}

}  // namespace wiper::physics
