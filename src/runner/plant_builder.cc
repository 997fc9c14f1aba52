#include "runner/plant_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>

#include "analytic/ball_orbits.h"
#include "analytic/planar_model.h"
#include "analytic/planar_projection.h"
#include "analytic/plants.h"
#include "analytic/wedge_orbits.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "physics/physics_plant.h"
#include "physics/variant_plants.h"

namespace wiper::runner {

namespace {

using scenario::Backend;
using scenario::InitialKind;
using scenario::Scenario;

// A controller parameter the orbit start needs (the sinusoid's amplitude and
// frequency define the orbit), as a number.
double controller_number(const Scenario& s, const std::string& name) {
  const auto found = s.controller.parameters.find(name);
  if (found == s.controller.parameters.end())
    throw ParameterError("initial.orbit", "needs controller.parameters." + name,
                         "a controller with a numeric " + name, "the orbit's fixed point depends on it");
  try {
    return std::stod(found->second);
  } catch (const std::exception&) {
    throw ParameterError("controller.parameters." + name, found->second, "a number",
                         "the orbit's fixed point depends on it");
  }
}

std::vector<double> pair_of(const std::vector<double>& values, const std::string& key) {
  if (values.size() != 2) throw ParameterError(key, std::to_string(values.size()) + " numbers", "2 numbers (x, y)");
  return values;
}

// The (n, m) orbit's right impact state under the controller's sinusoid
// (wedge_orbits.h), each variable scaled by 1 + perturbation.
analytic::SinusoidalOrbit scenario_orbit(const Scenario& s) {
  return analytic::sinusoidal_orbit(scenario::wedge_model(s.plant), analytic::Actuation::kRotational,
                                    {s.initial.n, s.initial.m}, deg_to_rad(controller_number(s, "amplitude_deg")),
                                    controller_number(s, "omega_radps"));
}

analytic::WedgeMapState orbit_impact_state(const analytic::SinusoidalOrbit& orbit, double perturbation) {
  analytic::WedgeMapState state = analytic::orbit_state_right(orbit);
  state.Vn *= 1.0 + perturbation;
  state.R *= 1.0 + perturbation;
  return state;
}

// The puck one tick after the orbit's right impact, in the planar model: the
// map state placed on the arm where the sinusoid (6.62) has it then
// (planar_projection.h), flown ballistically (5.1) off it, so that the
// physics starts in free flight.
analytic::PlanarState planar_orbit_start(const Scenario& s) {
  const analytic::SinusoidalOrbit orbit = scenario_orbit(s);
  const analytic::WedgeMapState impact = orbit_impact_state(orbit, s.initial.perturbation);
  const double A = orbit.amplitude, w = orbit.kinematics.omega_radps;
  const analytic::SinusoidalMotion right(A, w, 0.0, -A * std::sin(orbit.phase_right_rad));
  const analytic::SinusoidalMotion left(-A, w, 0.0, A * std::sin(orbit.phase_left_rad));
  const analytic::PlanarModel model = scenario::planar_model(s.plant);
  const analytic::PlanarState on_arm = analytic::to_planar_state(model.geometry, {&right, &left}, impact);
  return analytic::ballistic(model, on_arm, impact.t_s + s.controller.tick_s);
}

std::unique_ptr<Plant> wiper_map(const Scenario& s) {
  if (s.initial.kind != InitialKind::kOrbit)
    throw ParameterError("initial", "throw", "orbit",
                         "the rotational map starts from an impact state; throw the puck on exact-planar or physics");
  analytic::WiperMapPlantConfig config;
  config.model = scenario::wedge_model(s.plant);
  config.arm_min_rad = s.plant.arm_min;
  config.arm_max_rad = s.plant.arm_max;
  config.arm_length_m = s.plant.arm_length_m;
  config.start = orbit_impact_state(scenario_orbit(s), s.initial.perturbation);
  return std::make_unique<analytic::WiperMapPlant>(config);
}

// A Wiper start in the plane: the throw, or just after the orbit's impact.
analytic::PlanarState planar_start(const Scenario& s) {
  if (s.initial.kind == InitialKind::kOrbit) return planar_orbit_start(s);
  const auto p = pair_of(s.initial.position_m, "initial.throw.position_m");
  const auto v = pair_of(s.initial.velocity_mps, "initial.throw.velocity_mps");
  analytic::PlanarState start;
  start.t_s = s.initial.time_s;
  start.position = {p[0], p[1]};
  start.velocity = {v[0], v[1]};
  return start;
}

std::unique_ptr<Plant> ball(const Scenario& s) {
  analytic::BallPlantConfig config;
  config.model = scenario::ball_model(s.plant);
  config.dynamics = s.plant.backend == Backend::kMap ? analytic::BallDynamicsKind::kMap
                                                     : analytic::BallDynamicsKind::kExact;
  config.paddle_min_m = s.plant.arm_min;
  config.paddle_max_m = s.plant.arm_max;
  if (s.initial.kind == InitialKind::kOrbit) {
    const analytic::BallOrbit orbit = analytic::period_n_orbit(
        config.model, controller_number(s, "amplitude_m"), controller_number(s, "omega_radps"), s.initial.n);
    config.t0_s = orbit.fixed_point.t_s;
    config.ball_height_m = config.paddle_position_m = orbit.fixed_point.s_m;
    config.ball_velocity_mps = orbit.fixed_point.v_mps * (1.0 + s.initial.perturbation);
  } else {
    config.t0_s = s.initial.time_s;
    config.ball_height_m = s.initial.position_m.at(0);
    config.ball_velocity_mps = s.initial.velocity_mps.at(0);
  }
  return std::make_unique<analytic::BallPlant>(config);
}

// The square wedge's axes are the edges' inward normals, from the vertex.
std::unique_ptr<Plant> square_wedge(const Scenario& s) {
  if (s.initial.kind != InitialKind::kThrow)
    throw ParameterError("initial", "orbit", "throw", "the square wedge starts from a throw");
  const auto p = pair_of(s.initial.position_m, "initial.throw.position_m");
  const auto v = pair_of(s.initial.velocity_mps, "initial.throw.velocity_mps");
  const double c = std::sqrt(0.5);
  analytic::SquareWedgePlantConfig config;
  config.t0_s = s.initial.time_s;
  config.g_mps2 = s.plant.g_mps2;
  config.restitution = s.plant.restitution;
  config.edge_min_m = s.plant.arm_min;
  config.edge_max_m = s.plant.arm_max;
  config.height_m[0] = -c * p[0] + c * p[1];  // right edge: n = (-cos 45, sin 45)
  config.height_m[1] = c * p[0] + c * p[1];   // left edge:  n = (cos 45, sin 45)
  config.velocity_mps[0] = -c * v[0] + c * v[1];
  config.velocity_mps[1] = c * v[0] + c * v[1];
  return std::make_unique<analytic::SquareWedgePlant>(config);
}

// The arms' start: at rest at 0, or on the controller's first command (the
// runner asks for it, closed_loop/first_command.h), clamped to their range.
std::array<ArmSample, 2> arms_start(const Scenario& s, const ArmCommand* first) {
  std::array<ArmSample, 2> arms{};
  if (!first) return arms;
  for (std::size_t i = 0; i < 2; ++i) {
    const double position = std::clamp(first->arms[i].position, s.plant.arm_min, s.plant.arm_max);
    arms[i] = {position, position == first->arms[i].position ? first->arms[i].velocity : 0.0};
  }
  return arms;
}

std::unique_ptr<Plant> wiper_planar(const Scenario& s, const ArmCommand* first) {
  analytic::PlanarPlantConfig config;
  config.model = scenario::planar_model(s.plant);
  config.start = planar_start(s);
  config.start.last_edge.reset();
  config.arm_min_rad = s.plant.arm_min;
  config.arm_max_rad = s.plant.arm_max;
  config.arms = arms_start(s, first);
  return std::make_unique<analytic::PlanarPlant>(config);
}

}  // namespace

std::unique_ptr<physics::PhysicsPlant> build_wiper_physics_plant(const Scenario& s,
                                                                 const ArmCommand* first) {
  physics::PhysicsPlantConfig config;
  config.model = physics_model(s);
  const analytic::PlanarState start = planar_start(s);
  config.t0_s = start.t_s;
  config.puck.position = start.position;
  config.puck.velocity = start.velocity;
  config.arm_min_rad = s.plant.arm_min;
  config.arm_max_rad = s.plant.arm_max;
  config.arms = arms_start(s, first);
  return std::make_unique<physics::PhysicsPlant>(config);
}

namespace {

// What a scenario's plant section gives every Bullet plant with a puck alike:
// the mode, the table, the puck and the contact.
template <typename Config>
void set_puck_plant(const scenario::PlantSpec& plant, Config& config) {
  config.mode = plant.ideal_physics ? physics::PhysicsMode::kIdeal : physics::PhysicsMode::kFull;
  config.table.incline_rad = plant.incline_rad;
  config.table.g_mps2 = plant.gravity_mps2;
  config.puck.radius_m = plant.puck_radius_m;
  config.puck.mass_kg = plant.puck_mass_kg;
  config.puck.thickness_m = plant.puck_thickness_m;
  config.contact.restitution = plant.restitution;
  config.contact.friction = plant.friction;
}

std::unique_ptr<Plant> square_wedge_physics(const Scenario& s, const ArmCommand* first) {
  if (s.initial.kind != InitialKind::kThrow)
    throw ParameterError("initial", "orbit", "throw", "the square wedge starts from a throw");
  physics::SquareWedgePhysicsConfig config;
  set_puck_plant(s.plant, config);
  config.step_s = s.controller.tick_s;
  config.edge.mass_kg = s.plant.arm_mass_kg;
  config.t0_s = s.initial.time_s;
  const auto p = pair_of(s.initial.position_m, "initial.throw.position_m");
  const auto v = pair_of(s.initial.velocity_mps, "initial.throw.velocity_mps");
  config.puck_position_m = {p[0], p[1]};
  config.puck_velocity_mps = {v[0], v[1]};
  config.edge_min_m = s.plant.arm_min;
  config.edge_max_m = s.plant.arm_max;
  config.edges = arms_start(s, first);
  return physics::make_square_wedge_physics_plant(config);
}

// The throw's height is the ball's lowest point above the paddle's rest, as
// for the analytic point ball: the centre is a radius higher.
std::unique_ptr<Plant> ball_physics(const Scenario& s, const ArmCommand* first) {
  if (s.initial.kind != InitialKind::kThrow)
    throw ParameterError("initial", "orbit", "throw", "the physics ball starts from a throw");
  physics::BallPhysicsConfig config;
  config.mode = s.plant.ideal_physics ? physics::PhysicsMode::kIdeal : physics::PhysicsMode::kFull;
  config.step_s = s.controller.tick_s;
  config.g_mps2 = s.plant.g_mps2;
  config.paddle.mass_kg = s.plant.arm_mass_kg;
  config.restitution = s.plant.restitution;
  config.t0_s = s.initial.time_s;
  config.ball_height_m = s.initial.position_m.at(0) + config.ball.radius_m;
  config.ball_velocity_mps = s.initial.velocity_mps.at(0);
  config.paddle_min_m = s.plant.arm_min;
  config.paddle_max_m = s.plant.arm_max;
  config.paddle_start = arms_start(s, first)[0];
  return physics::make_ball_physics_plant(config);
}

}  // namespace

physics::PhysicsModel physics_model(const Scenario& s) {
  physics::PhysicsModel model;
  set_puck_plant(s.plant, model);
  model.theta_rad = s.plant.theta_rad;
  model.pivot_separation_m = s.plant.pivot_separation_m;
  model.arm.mass_kg = s.plant.arm_mass_kg;
  model.arm.length_m = s.plant.arm_length_m;
  model.motor.servo_gain_per_s = s.motors.servo_gain_per_s;
  model.motor.torque_limit_Nm = s.motors.torque_limit_nm;
  model.motor.speed_limit_radps = s.motors.speed_limit_radps;
  model.motor.rotor_inertia_kgm2 = s.motors.rotor_inertia_kgm2;
  model.step_s = s.controller.tick_s;
  model.validate();
  return model;
}

const std::vector<PlantFactoryEntry>& plant_factories() {
  // The builders that ignore the controller start from the initial state alone.
  static const std::vector<PlantFactoryEntry> table = {
      {PlantKind::kWiper, Backend::kPhysics,
       [](const Scenario& s, const ArmCommand* first) -> std::unique_ptr<Plant> {
         return build_wiper_physics_plant(s, first);
       },
       true},
      {PlantKind::kWiper, Backend::kExactPlanar, &wiper_planar, true},
      {PlantKind::kWiper, Backend::kMap, [](const Scenario& s, const ArmCommand*) { return wiper_map(s); }, false},
      {PlantKind::kSquareWedge, Backend::kPhysics, &square_wedge_physics, true},
      {PlantKind::kSquareWedge, Backend::kExact,
       [](const Scenario& s, const ArmCommand*) { return square_wedge(s); }, false},
      {PlantKind::kBall, Backend::kPhysics, &ball_physics, true},
      {PlantKind::kBall, Backend::kExact, [](const Scenario& s, const ArmCommand*) { return ball(s); }, false},
      {PlantKind::kBall, Backend::kMap, [](const Scenario& s, const ArmCommand*) { return ball(s); }, false},
  };
  return table;
}

namespace {

const PlantFactoryEntry& factory_of(const Scenario& s) {
  for (const PlantFactoryEntry& entry : plant_factories())
    if (entry.kind == s.plant.kind && entry.backend == s.plant.backend) return entry;
  throw ParameterError("plant.backend", to_string(s.plant.backend),
                       "a backend that runs for this plant (see docs/scenarios.md)");
}

}  // namespace

std::unique_ptr<Plant> build_plant(const Scenario& s, const ArmCommand* first_command) {
  return factory_of(s).build(s, first_command);
}

double start_time_s(const Scenario& s) {
  return s.plant.kind == PlantKind::kWiper ? planar_start(s).t_s : s.initial.time_s;
}

std::optional<ArmCommand> first_command_for(const Scenario& s, controllers::Controller& controller) {
  if (!factory_of(s).arms_start_on_first_command) return std::nullopt;
  return closed_loop::first_command(controller, scenario::controller_constants(s), start_time_s(s));
}

}  // namespace wiper::runner
