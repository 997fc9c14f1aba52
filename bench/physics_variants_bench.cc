// The physics variants' cost: real-time factor of each plant (the square wedge
// with sliding edges and the ball on its paddle, full and ideal modes, plates on
// a sinusoid, the contact scan, impact refinement and lost checks every step),
// and a bare Bullet world of the same bodies and solver settings stepped in the
// same run through the same throws (the servo's forces replayed), for the
// ratio of our step to Bullet's own.
#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "analytic/ball_orbits.h"
#include "core/units.h"
#include "physics/ball_physics_plant.h"
#include "physics/refining_world.h"
#include "physics/square_wedge_physics_plant.h"

namespace {

using namespace wiper;
using namespace wiper::physics;

constexpr double kStep = 1e-3;

ArmSetpoint sinusoid(double amplitude, double omega, double phase, double t) {
  const double a = omega * t + phase;
  return {amplitude * std::sin(a), amplitude * omega * std::cos(a), -amplitude * omega * omega * std::sin(a)};
}

// Both worlds juggle their period-one orbit (a stable one, Gamma = 0.9 at
// e = 0.7), started 0.1 s after an impact on it.
constexpr double kGamma = 0.9, kAfterImpact = 0.1;
struct OrbitStart {
  double t_s, amplitude_m, height_m, velocity_mps, apex_m;
};
OrbitStart orbit_start(double g, double omega) {
  analytic::BallModel model;
  model.g_mps2 = g;
  const double amplitude = analytic::ball_amplitude_m(model, kGamma, omega);
  const analytic::BallOrbit orbit = analytic::period_n_orbit(model, amplitude, omega, 1);
  const double s = orbit.fixed_point.s_m, v = orbit.fixed_point.v_mps, tau = kAfterImpact;
  return {orbit.fixed_point.t_s + tau, amplitude, s + v * tau - g * tau * tau / 2, v - g * tau, s + v * v / (2 * g)};
}

// The wedge: two balls in anti-phase along the edges' normals, 0.8 s flights.
const double kWedgeOmega = 2.5 * kPi;
double g_axis() { return SquareWedgePhysicsConfig{}.plane_gravity_mps2() * std::sqrt(0.5); }
const OrbitStart& wedge_orbit() {
  static const OrbitStart start = orbit_start(g_axis(), kWedgeOmega);
  return start;
}
ArmCommand wedge_command(double t) {
  ArmCommand c;
  c.arms[0] = sinusoid(wedge_orbit().amplitude_m, kWedgeOmega, 0, t);
  c.arms[1] = sinusoid(wedge_orbit().amplitude_m, kWedgeOmega, -kPi, t);
  return c;
}
SquareWedgePhysicsConfig wedge_config(physics::PhysicsMode mode) {
  const OrbitStart& o = wedge_orbit();
  SquareWedgePhysicsConfig config;
  config.mode = mode;
  config.t0_s = o.t_s;
  const double r = config.puck.radius_m, c = std::sqrt(0.5), tau = kAfterImpact;
  const double h_right = o.height_m + r, h_left = o.apex_m - g_axis() * tau * tau / 2 + r;
  const double v_right = o.velocity_mps, v_left = -g_axis() * tau;
  config.puck_position_m = {c * (h_left - h_right), c * (h_left + h_right)};
  config.puck_velocity_mps = {c * (v_left - v_right), c * (v_left + v_right)};
  const ArmCommand start = wedge_command(o.t_s);
  for (std::size_t i = 0; i < 2; ++i) config.edges[i] = {start.arms[i].position, start.arms[i].velocity};
  return config;
}

// The ball: 0.5 s flights.
const double kPaddleOmega = 4 * kPi;
const OrbitStart& ball_orbit() {
  static const OrbitStart start = orbit_start(9.81, kPaddleOmega);
  return start;
}
ArmCommand ball_command(double t) {
  ArmCommand c;
  c.arms[0] = sinusoid(ball_orbit().amplitude_m, kPaddleOmega, 0, t);
  return c;
}
BallPhysicsConfig ball_config(physics::PhysicsMode mode) {
  const OrbitStart& o = ball_orbit();
  BallPhysicsConfig config;
  config.mode = mode;
  config.t0_s = o.t_s;
  config.ball_height_m = o.height_m + config.ball.radius_m;
  config.ball_velocity_mps = o.velocity_mps;
  const ArmSetpoint start = ball_command(o.t_s).arms[0];
  config.paddle_start = {start.position, start.velocity};
  return config;
}

// Steps a plant one tick per iteration (on a fixed tick grid from its start),
// rebuilding it whenever it loses its object.
void run_plant(benchmark::State& state, const std::function<std::unique_ptr<Plant>()>& make,
               ArmCommand (*command)(double)) {
  auto plant = make();
  std::vector<TrueImpact> impacts;
  long steps = 0, restarts = 0;
  double t0 = plant->time_s();
  long tick = 0;
  for (auto _ : state) {
    const double t = plant->time_s();
    if (plant->advance(t0 + static_cast<double>(++tick) * kStep, command(t), impacts) == PlantStatus::kLost) {
      plant = make();
      t0 = plant->time_s();
      tick = 0;
      ++restarts;
    }
    ++steps;
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(steps) * kStep, benchmark::Counter::kIsRate);
  state.counters["impacts"] = static_cast<double>(impacts.size());
  state.counters["restarts"] = static_cast<double>(restarts);
}

void BM_SquareWedgeFull(benchmark::State& state) {
  run_plant(state, [] { return make_square_wedge_physics_plant(wedge_config(physics::PhysicsMode::kFull)); },
            wedge_command);
}
void BM_SquareWedgeIdeal(benchmark::State& state) {
  run_plant(state, [] { return make_square_wedge_physics_plant(wedge_config(physics::PhysicsMode::kIdeal)); },
            wedge_command);
}
// The bare worlds: the same bodies, made by the same code, from the same
// start, each plate given at each step the force the full world's servo
// applied then (recorded in an untimed run of the world, until it loses its
// object or for 20 s), nothing of ours; replayed from the start again at the
// recording's end.
using Forces = std::vector<std::array<double, 2>>;
Forces record_forces(RefiningWorld world, ArmCommand (*command)(double)) {
  Forces forces;
  std::vector<ImpactRecord> impacts;
  while (world.lost_reason().empty() && forces.size() < 20000) {
    const double t = world.time_s();
    world.step(command(t), t, impacts);
    forces.push_back({world.edge_effort(0), world.edge_effort(1)});
  }
  return forces;
}
void run_bare(benchmark::State& state, const std::function<BareWorld()>& make, const Forces& forces) {
  BareWorld world = make();
  long steps = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == forces.size()) {
      world = make();
      k = 0;
    }
    world.step(forces[k]);
    ++k;
    ++steps;
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(steps) * kStep, benchmark::Counter::kIsRate);
}
void BM_SquareWedgeBareBullet(benchmark::State& state) {
  const SquareWedgePhysicsConfig config = wedge_config(physics::PhysicsMode::kFull);
  const PlateWorldModel model = square_wedge_world_model(config);
  const ObjectState start = square_wedge_world_start(config);
  const Forces forces = record_forces(RefiningWorld(model, config.t0_s, start, config.edges), wedge_command);
  run_bare(state, [&] { return BareWorld(model, start, config.edges); }, forces);
}
void BM_BallFull(benchmark::State& state) {
  run_plant(state, [] { return make_ball_physics_plant(ball_config(physics::PhysicsMode::kFull)); }, ball_command);
}
void BM_BallIdeal(benchmark::State& state) {
  run_plant(state, [] { return make_ball_physics_plant(ball_config(physics::PhysicsMode::kIdeal)); }, ball_command);
}
void BM_BallBareBullet(benchmark::State& state) {
  const BallPhysicsConfig config = ball_config(physics::PhysicsMode::kFull);
  const PlateWorldModel model = ball_world_model(config);
  const ObjectState start{{0.0, config.ball_height_m}, {0.0, config.ball_velocity_mps}, 0.0};
  const std::array<ArmSample, 2> paddle{config.paddle_start, ArmSample{}};
  const Forces forces = record_forces(RefiningWorld(model, config.t0_s, start, paddle), ball_command);
  run_bare(state, [&] { return BareWorld(model, start, paddle); }, forces);
}
BENCHMARK(BM_SquareWedgeFull);
BENCHMARK(BM_SquareWedgeIdeal);
BENCHMARK(BM_SquareWedgeBareBullet);
BENCHMARK(BM_BallFull);
BENCHMARK(BM_BallIdeal);
BENCHMARK(BM_BallBareBullet);

}  // namespace
