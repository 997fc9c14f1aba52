// Open loop on the Bullet plant: the registry's "sinusoidal" controller, (6.62)
// per arm with the phase (6.58), at theta = 40 deg, A = 9 deg, omega = 1.1 pi
// rad/s (e = 0.7, table 15 deg), through run_closed_loop with an ideal impact
// sensor. The puck is thrown into the wedge off the orbit; the period-one orbit
// (Section 6.5) must attract it: right and left impacts alternate and every
// flight lasts pi / omega (n = 2m - 1 = 1) to 0.5 %, in ideal AND full mode.
//
// Measured (1 kHz, 1.2 m arms, puck thrown at t0 = 0.72 s from (0, 0.9) m at
// (-1.2, 0.2) m/s, 60 s, 66 impacts; torque servo, docs/physics.md):
//   ideal:                 every flight within 0.5 % from impact 22; steady flight
//                          0.909085 s (pi/omega 0.909091, -6.7e-6); impacts 0.9182 m
//                          from both pivots; no spin (frictionless).
//   full, defaults (1 kg arms, 5 N m, mu 0.3): LOST after 8 impacts (5.57 s). It is
//                          the arm's finite mass: against a 1 kg, 1.2 m arm (0.48
//                          kg m^2 about its pivot, 0.57 kg at 0.92 m) a 50 g puck's
//                          restitution relative to the arm's commanded motion is
//                          1.7 * 0.57 / 0.62 - 1 = 0.563, not 0.7, and at e = 0.563 the
//                          9 deg sinusoid sits 0.44 deg above the orbit's existence
//                          limit (8.56 deg): the exact model (ideal mode) with e =
//                          0.563 loses this throw too. Neither torque (500 N m) nor
//                          friction 0 saves it: a motor cannot act inside an impact.
//   full, 4 kg arms, 20 N m, mu 0.3: within 0.5 % from impact 18; steady flight
//                          0.909086 s (-5e-6); impacts 0.869 m out; spin +-0.04 rad/s
//                          (e_eff 0.66 at the orbit, higher nearer the pivots). 2 kg arms are lost for
//                          every torque and friction tried; 3 kg converge from this
//                          throw but not from one 4 % slower; 5 kg need more than
//                          10 N m (inertia plus gravity torque peak near 10 N m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "controllers/registry.h"
#include "physics/physics_plant.h"
#include "start_on_command.h"
#include "closed_loop/closed_loop.h"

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
const ObjectState kThrow{{0.0, 0.9}, {-1.2, 0.2}, 0.0};

struct FullSettings {
  double friction = 0.3, torque_limit_Nm = 5.0, arm_mass_kg = 1.0;  // the defaults
};
// Arms heavy enough for the two-body restitution to stay near e (a steel bar of
// 1.2 m x 20 x 21 mm, or a lighter arm plus its gearbox's reflected rotor
// inertia), with a motor of 20 N m: 2.4 times the 8.2 N m peak that the
// sinusoid's acceleration and the arm's weight on the incline demand.
constexpr FullSettings kHeavyArms{0.3, 20.0, 4.0};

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
  config.model.arm.mass_kg = full.arm_mass_kg;
  config.puck = kThrow;
  config.t0_s = kThrowTime_s;
  test::start_arms_on_first_command(config, *sinusoidal());
  return config;
}

struct OrbitRun {
  closed_loop::ClosedLoopResult result;
  std::vector<ImpactRecord> records;
  int converged_from = -1;  // first impact after which every flight is within tolerance
};

OrbitRun run_open_loop(PhysicsMode mode, FullSettings full, double duration_s,
                       double restitution = 0.7) {
  PhysicsPlantConfig config = thrown_puck(mode, full);
  config.model.contact.restitution = restitution;
  PhysicsPlant plant(config);
  auto controller = sinusoidal();
  sensors::ImpactSensor sensor(sensors::ImpactSensorModel{}, 2);  // ideal
  closed_loop::ClosedLoopOptions options;
  options.duration_s = duration_s;
  OrbitRun out;
  out.result = closed_loop::run_closed_loop(plant, *controller, sensor, plant.nominal_constants(), options);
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
  if (run.result.outcome != closed_loop::RunOutcome::kCompleted)
    for (const ImpactRecord& r : run.records)
      std::printf("  t %.4f arm %d at %.4f m, vn %.3f -> %.3f m/s, arm %.4f rad %.3f rad/s\n", r.truth.t_s,
                  r.truth.arm, r.truth.contact_position, r.truth.normal_velocity_before,
                  r.truth.normal_velocity_after, r.truth.arm_position, r.truth.arm_velocity);
  ASSERT_EQ(run.result.outcome, closed_loop::RunOutcome::kCompleted) << run.result.reason;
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

TEST(OpenLoopOrbit, SinusoidStabilisesPeriodOneFullHeavyArms) {
  check_period_one(PhysicsMode::kFull, kHeavyArms, "full, 4 kg arms, 20 N m, mu 0.3");
}

// The defaults' 1 kg arms recoil: the puck is lost. The test pins the cause, not
// only the outcome: the exact model with the two-body restitution those arms
// give at the orbit (0.563) loses the same throw, and a 100 times stronger
// motor does not help (it cannot act within the impact's step).
TEST(OpenLoopOrbit, FullModeWithDefaultArmsLosesThePuck) {
  const OrbitRun run = run_open_loop(PhysicsMode::kFull, {}, 60.0);
  std::printf("full, defaults: %s after %zu impacts\n", run.result.reason.c_str(),
              run.result.true_impacts.size());
  EXPECT_EQ(run.result.outcome, closed_loop::RunOutcome::kLost);
  EXPECT_LT(run.result.true_impacts.size(), 20u);

  const OrbitRun strong = run_open_loop(PhysicsMode::kFull, {0.3, 500.0, 1.0}, 60.0);
  std::printf("full, 1 kg arms, 500 N m: %s after %zu impacts\n", strong.result.reason.c_str(),
              strong.result.true_impacts.size());
  EXPECT_EQ(strong.result.outcome, closed_loop::RunOutcome::kLost);

  const PhysicsModel defaults;
  const double r = 0.918;  // the orbit's impact distance (ideal run above)
  const double arm_mass_at_r = defaults.arm_pivot_inertia_kgm2() / (r * r);
  const double m = defaults.puck.mass_kg;
  const double e_eff = (1 + defaults.contact.restitution) * arm_mass_at_r / (m + arm_mass_at_r) - 1;
  EXPECT_NEAR(e_eff, 0.563, 0.001);
  const OrbitRun exact = run_open_loop(PhysicsMode::kIdeal, {}, 60.0, e_eff);
  std::printf("ideal, e = %.3f: %s after %zu impacts\n", e_eff, exact.result.reason.c_str(),
              exact.result.true_impacts.size());
  EXPECT_EQ(exact.result.outcome, closed_loop::RunOutcome::kLost);
}

}  // namespace
}  // namespace wiper::physics
