// The physics world's cost: real-time factor of the full world (a puck
// juggled by two servoed arms on the thesis's sinusoid, the contact scan and
// impact refinement every step), and a bare Bullet world of the same bodies
// stepped in the same run, for the ratio of our step to Bullet's own.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "physics/physics_world.h"

namespace {

using wiper::ArmCommand;
using namespace wiper::physics;

constexpr double kAmplitude = 9.0 * std::numbers::pi / 180, kOmega = 1.1 * std::numbers::pi;

ArmCommand sinusoid(double t) {
  ArmCommand command;
  for (auto& arm : command.arms)
    arm = {kAmplitude * std::sin(kOmega * t), kAmplitude * kOmega * std::cos(kOmega * t),
           -kAmplitude * kOmega * kOmega * std::sin(kOmega * t)};
  return command;
}

void BM_FullWorld(benchmark::State& state) {
  PhysicsModel model;
  const wiper::ArmSample start{0.0, kAmplitude * kOmega};
  std::vector<ImpactRecord> impacts;
  auto world = std::make_unique<PhysicsWorld>(model, 0.0, ObjectState{{0.02, 0.35}, {0.6, 0.4}, 0}, std::array{start, start});
  long steps = 0;
  for (auto _ : state) {
    if (!world->lost_reason().empty())
      world = std::make_unique<PhysicsWorld>(model, 0.0, ObjectState{{0.02, 0.35}, {0.6, 0.4}, 0}, std::array{start, start});
    const double t = world->time_s();
    world->step(sinusoid(t), t, impacts);
    ++steps;
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(steps) * model.step_s, benchmark::Counter::kIsRate);
  state.counters["impacts"] = static_cast<double>(impacts.size());
}
BENCHMARK(BM_FullWorld);

void BM_BareBullet(benchmark::State& state) {
  PhysicsModel model;
  BareBulletWorld world(model);
  long steps = 0;
  for (auto _ : state) {
    world.step();
    ++steps;
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(steps) * model.step_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareBullet);

}  // namespace
