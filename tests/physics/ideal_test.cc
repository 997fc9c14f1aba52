// Ideal mode against the exact planar model (analytic/planar_dynamics.h):
// the next impact predicted from each physics impact state, the energy of an
// elastic unactuated wedge, and a lost puck.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "analytic/motion.h"
#include "analytic/planar_dynamics.h"
#include "physics/physics_plant.h"

namespace wiper::physics {
namespace {

constexpr double kAmplitude = 0.05, kOmega = 1.1 * std::numbers::pi, kTick = 1e-3;

// The piecewise quadratic the plant's arms follow: at each tick the sinusoid's
// position, rate and acceleration, held until the next tick.
class TickedSinusoid final : public analytic::Motion {
 public:
  analytic::MotionSample at(double t) const override {
    const double t0 = std::floor(t / kTick + 1e-9) * kTick, tau = t - t0;
    const ArmSetpoint s = setpoint(t0);
    return {s.position + s.velocity * tau + s.acceleration * tau * tau / 2,
            s.velocity + s.acceleration * tau, s.acceleration};
  }
  double sampling_step_s() const override { return kTick; }
  static ArmSetpoint setpoint(double t) {
    const double w = kOmega;
    return {kAmplitude * std::sin(w * t), kAmplitude * w * std::cos(w * t),
            -kAmplitude * w * w * std::sin(w * t)};
  }
};

PhysicsPlantConfig ideal_config(double e, bool actuated) {
  PhysicsPlantConfig config;
  config.model.mode = PhysicsMode::kIdeal;
  config.model.contact.restitution = e;
  config.puck = {{0.02, 0.35}, {0.6, 0.4}, 0.0};
  if (actuated) config.arms = {ArmSample{0.0, kAmplitude * kOmega}, ArmSample{0.0, kAmplitude * kOmega}};
  return config;
}

void run(PhysicsPlant& plant, bool actuated, int impacts_wanted) {
  std::vector<TrueImpact> impacts;
  while (static_cast<int>(plant.impact_records().size()) < impacts_wanted && plant.time_s() < 60) {
    ArmCommand command;
    if (actuated) command.arms[0] = command.arms[1] = TickedSinusoid::setpoint(plant.time_s());
    if (plant.advance(plant.time_s() + kTick, command, impacts) != PlantStatus::kRunning) break;
  }
}

analytic::PlanarModel planar_of(const PhysicsModel& m) {
  analytic::PlanarModel planar;
  planar.geometry = {m.theta_rad, m.pivot_separation_m, m.arm.length_m, m.puck.radius_m};
  planar.restitution = m.contact.restitution;
  planar.g_mps2 = m.plane_gravity_mps2();
  return planar;
}

void expect_agreement(bool actuated) {
  PhysicsPlant plant(ideal_config(0.9, actuated));
  run(plant, actuated, 30);
  const auto& records = plant.impact_records();
  ASSERT_GE(records.size(), actuated ? 5u : 8u) << plant.lost_reason();
  const analytic::PlanarModel planar = planar_of(ideal_config(0.9, actuated).model);
  TickedSinusoid sinusoid;
  analytic::FixedMotion fixed;
  const analytic::Motion& motion = actuated ? static_cast<const analytic::Motion&>(sinusoid) : fixed;
  const analytic::EdgeMotions motions{&motion, &motion};
  double worst = 0;
  for (std::size_t i = 0; i + 1 < records.size(); ++i) {
    const ImpactRecord& a = records[i];
    const ImpactRecord& b = records[i + 1];
    const analytic::PlanarState state{a.truth.t_s, a.after.position, a.after.velocity,
                                      static_cast<Edge>(a.truth.arm)};
    const analytic::PlanarEvent next = analytic::next_impact(planar, motions, state);
    ASSERT_EQ(next.status, analytic::PlanarStatus::kImpact) << next.reason;
    EXPECT_EQ(index_of(next.edge), b.truth.arm);
    const double flight = b.truth.t_s - a.truth.t_s;
    worst = std::max({worst, std::abs(next.state.t_s - b.truth.t_s) / flight,
                      (next.velocity_before - b.before.velocity).norm() / b.before.velocity.norm(),
                      (next.state.velocity - b.after.velocity).norm() / b.after.velocity.norm()});
  }
  std::printf("ideal vs planar (%s): %zu impacts, worst relative difference %.3g\n",
              actuated ? "sinusoidal arms" : "fixed arms", records.size(), worst);
  EXPECT_LT(worst, 1e-4);
}

TEST(Ideal, AgreesWithTheExactPlanarModelOnFixedArms) { expect_agreement(false); }
TEST(Ideal, AgreesWithTheExactPlanarModelOnSinusoidalArms) { expect_agreement(true); }

TEST(Ideal, ElasticUnactuatedWedgeKeepsItsEnergy) {
  PhysicsPlant plant(ideal_config(1.0, false));
  const double g = plant.nominal_constants().g_mps2;
  const auto energy = [g](const ObjectState& p) { return g * p.position.y() + p.velocity.squaredNorm() / 2; };
  const double e0 = energy(plant.puck());
  run(plant, false, 50);
  ASSERT_EQ(plant.impact_records().size(), 50u) << plant.lost_reason();
  double drift = 0;
  for (const ImpactRecord& impact : plant.impact_records())
    drift = std::max(drift, std::abs(energy(impact.after) / e0 - 1));
  drift = std::max(drift, std::abs(energy(plant.puck()) / e0 - 1));
  std::printf("elastic wedge: relative energy drift over 50 impacts %.3g\n", drift);
  EXPECT_LT(drift, 1e-3);
}

TEST(Lost, APuckThrownOverAnArmIsLostWithAReason) {
  PhysicsPlantConfig config;
  config.puck = {{0.0, 0.3}, {3.0, 2.5}, 0.0};  // over the right arm's tip (L = 0.6 m)
  PhysicsPlant plant(config);
  std::vector<TrueImpact> impacts;
  PlantStatus status = PlantStatus::kRunning;
  for (int k = 0; k < 5000 && status == PlantStatus::kRunning; ++k)
    status = plant.advance(plant.time_s() + kTick, ArmCommand{}, impacts);
  EXPECT_EQ(status, PlantStatus::kLost);
  EXPECT_NE(plant.lost_reason().find("over the tip of the right arm"), std::string::npos)
      << plant.lost_reason();
}

TEST(Lost, APuckFallingBetweenThePivotsIsLost) {
  PhysicsPlantConfig config;
  config.puck = {{0.0, 0.1}, {0.0, -1.0}, 0.0};  // 2 r = 6 cm < d = 10 cm
  PhysicsPlant plant(config);
  std::vector<TrueImpact> impacts;
  PlantStatus status = PlantStatus::kRunning;
  for (int k = 0; k < 1000 && status == PlantStatus::kRunning; ++k)
    status = plant.advance(plant.time_s() + kTick, ArmCommand{}, impacts);
  EXPECT_EQ(status, PlantStatus::kLost);
  EXPECT_NE(plant.lost_reason().find("between the pivots"), std::string::npos) << plant.lost_reason();
}

}  // namespace
}  // namespace wiper::physics
