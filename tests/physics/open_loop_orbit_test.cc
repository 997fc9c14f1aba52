// Open loop on the Bullet plant: the registry's "sinusoidal" controller, (6.62)
// per arm with the phase (6.58), at theta = 40 deg, A = 9 deg, omega = 1.1 pi
// rad/s (e = 0.7, table 15 deg), through run_closed_loop with an ideal impact
// sensor. The puck is thrown into the wedge off the orbit; the period-one orbit
// (Section 6.5) must attract it: right and left impacts alternate and every
// flight lasts pi / omega (n = 2m - 1 = 1) to 0.5 %, in ideal AND full mode.
//
// Measured (1 kHz, 1.2 m arms, puck thrown at t0 = 0.72 s from (0, 0.9) m at
// (-1.2, 0.2) m/s, 60 s, 66 impacts):
//   ideal:                 every flight within 0.5 % from impact 22; steady flight
//                          0.909085 s (pi/omega 0.909091, -6.7e-6); impacts 0.9182 m
//                          from both pivots; no spin (frictionless).
//   full, mu 0, 500 N m:   within 0.5 % from impact 22; 0.909100 s (+9.8e-6);
//                          0.9176 / 0.9179 m; spin 0.
//   full, defaults (mu 0.3, 5 N m): LOST between the pivots at 5.57 s after 8
//                          impacts. Also lost: mu 0 with 5 or 50 N m. mu 0.3 with
//                          500 N m: 60 s survived, steady flight 0.909753 s (+0.07 %),
//                          spin +-0.07 rad/s, but the last flights are not all
//                          within 0.5 % (not converged by this test's criterion).
//   So full mode needs the motor's torque limit raised (the arm's recoil) AND
//   friction removed; the test says so in its settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "controllers/registry.h"
#include "physics/physics_plant.h"
#include "start_on_command.h"
#include "run/closed_loop.h"

namespace wiper::physics {
namespace {

constexpr double kOmega = 1.1 * std::numbers::pi;
constexpr double kHalfPeriod = std::numbers::pi / kOmega;  // the period-one flight time
constexpr double kTolerance = 0.005;                        // 0.5 %
// The orbit's impacts lie 0.92 m from the pivots (vy = g T / 2, the velocity
// normal to the face at impact): beyond the default 0.6 m arm, so the arms
// here are 1.2 m (PlantConstants' default arm length).
constexpr double kArmLength_m = 1.2;
// Thrown across the top of the wedge at t0 = 0.72 s, near the apex of the
// orbit's right-to-left flight (0.99 m, -1.375 m/s) but 9 cm low, 13 % slow
// and rising.
constexpr double kThrowTime_s = 0.72;
const PuckState kThrow{{0.0, 0.9}, {-1.2, 0.2}, 0.0};

struct FullSettings {
  double friction = 0.3, torque_limit_Nm = 5.0;  // the defaults
};

std::unique_ptr<controllers::Controller> sinusoidal() {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  controllers::ControllerSpec spec;
  spec.name = "sinusoidal";
  spec.parameters = {{"amplitude_deg", "9"}, {"omega_radps", std::to_string(kOmega)}};
  return registry.create(spec, PlantKind::kWiper);
}

// The arms start where the controller's first command puts them, at its rate
// (physics_world.h: else the servo saturates for about a second).
PhysicsPlantConfig thrown_puck(PhysicsMode mode, FullSettings full) {
  PhysicsPlantConfig config;
  config.model.mode = mode;
  config.model.arm.length_m = kArmLength_m;
  config.model.contact.friction = full.friction;
  config.model.motor.torque_limit_Nm = full.torque_limit_Nm;
  config.puck = kThrow;
  config.t0_s = kThrowTime_s;
  test::start_arms_on_first_command(config, *sinusoidal());
  return config;
}

struct OrbitRun {
  run::ClosedLoopResult result;
  std::vector<PhysicsImpact> records;
  int converged_from = -1;  // first impact after which every flight is within tolerance
};

OrbitRun run_open_loop(PhysicsMode mode, FullSettings full, double duration_s) {
  PhysicsPlant plant(thrown_puck(mode, full));
  auto controller = sinusoidal();
  sensors::ImpactSensor sensor(sensors::ImpactSensorModel{}, 2);  // ideal
  run::ClosedLoopOptions options;
  options.duration_s = duration_s;
  OrbitRun out;
  out.result = run::run_closed_loop(plant, *controller, sensor, plant.nominal_constants(), options);
  out.records = plant.impact_records();
  const auto& impacts = out.result.true_impacts;
  out.converged_from = static_cast<int>(impacts.size());
  for (int k = static_cast<int>(impacts.size()) - 1; k >= 1; --k) {
    const double flight = impacts[k].t_s - impacts[k - 1].t_s;
    if (std::abs(flight / kHalfPeriod - 1) > kTolerance || impacts[k].arm == impacts[k - 1].arm) break;
    out.converged_from = k - 1;
  }
  return out;
}

void check_period_one(PhysicsMode mode, FullSettings full, const char* label) {
  const OrbitRun run = run_open_loop(mode, full, 60.0);
  const auto& impacts = run.result.true_impacts;
  if (run.result.outcome != run::RunOutcome::kCompleted)
    for (const PhysicsImpact& r : run.records)
      std::printf("  t %.4f arm %d at %.4f m, vn %.3f -> %.3f m/s, arm %.4f rad %.3f rad/s\n", r.truth.t_s,
                  r.truth.arm, r.truth.contact_position, r.truth.normal_velocity_before,
                  r.truth.normal_velocity_after, r.truth.arm_position, r.truth.arm_velocity);
  ASSERT_EQ(run.result.outcome, run::RunOutcome::kCompleted) << run.result.reason;
  ASSERT_GE(impacts.size(), 60u) << label;
  const std::size_t n = impacts.size();
  double flight = 0, distance[2] = {0, 0}, spin[2] = {0, 0};
  const int tail = 20;  // the steady state: the last 20 impacts
  for (std::size_t k = n - tail; k < n; ++k) {
    flight += (impacts[k].t_s - impacts[k - 1].t_s) / tail;
    distance[impacts[k].arm] += impacts[k].contact_position / (tail / 2);
    spin[impacts[k].arm] += run.records[k].after.spin_radps / (tail / 2);
  }
  std::printf("%s: %zu impacts, within 0.5%% from impact %d; steady flight %.6f s (pi/omega %.6f s, "
              "error %.2e); impact distance right %.4f m left %.4f m; spin after right %.3f, after "
              "left %.3f rad/s\n",
              label, n, run.converged_from, flight, kHalfPeriod, flight / kHalfPeriod - 1,
              distance[0], distance[1], spin[0], spin[1]);
  // Attracted, not merely surviving: the orbit is reached within a few impacts
  // of the throw and held for the rest of the minute.
  EXPECT_LE(run.converged_from, 30) << label;
  EXPECT_NEAR(flight, kHalfPeriod, kTolerance * kHalfPeriod) << label;
  // Symmetric orbit: both arms are hit at the same distance from their pivots.
  EXPECT_NEAR(distance[0], distance[1], 2e-3) << label;
  EXPECT_GT(distance[0], 0.0) << label;
  EXPECT_LT(distance[0], kArmLength_m) << label;
}

TEST(OpenLoopOrbit, SinusoidStabilisesPeriodOneIdeal) {
  check_period_one(PhysicsMode::kIdeal, {}, "ideal");
}

// Full mode needs a stiff motor and no friction (measured, not tuned silently):
// with the default 5 N m the 1 kg arm recoils from each 0.14 N m s impact and
// the puck is lost (next test); with 500 N m and friction 0.3 the flights
// settle to 0.07 % but not all within 0.5 %.
TEST(OpenLoopOrbit, SinusoidStabilisesPeriodOneFullStiffFrictionless) {
  check_period_one(PhysicsMode::kFull, {0.0, 500.0}, "full, mu 0, 500 N m");
}

TEST(OpenLoopOrbit, FullModeWithDefaultMotorLosesThePuck) {
  const OrbitRun run = run_open_loop(PhysicsMode::kFull, {}, 60.0);
  std::printf("full, defaults: %s after %zu impacts\n", run.result.reason.c_str(),
              run.result.true_impacts.size());
  EXPECT_EQ(run.result.outcome, run::RunOutcome::kLost);
}

}  // namespace
}  // namespace wiper::physics
