// The physics world's cost: real-time factor of the full world (a puck
// juggled by two servoed arms on the thesis's sinusoid, the contact scan,
// impact refinement and lost checks every step), and a bare Bullet world of the
// same bodies, made by the same code, stepped in the same run through the same
// throws: the same start, each arm given at each step the torque the full
// world's servo applied then (recorded in an untimed run), over the same
// episodes (the full world's, from its start until it loses the puck). Both
// report the impacts they meet per episode, to show that the contacts are
// alike; the ratio of their times per step is our overhead over Bullet's own.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "physics/refining_world.h"

namespace {

using wiper::ArmCommand;
using wiper::ImpactRecord;
using wiper::ObjectState;
using namespace wiper::physics;

constexpr double kAmplitude = 9.0 * std::numbers::pi / 180, kOmega = 1.1 * std::numbers::pi;
constexpr long kMaxEpisodeSteps = 20000;

ArmCommand sinusoid(double t) {
  ArmCommand command;
  for (auto& arm : command.arms)
    arm = {kAmplitude * std::sin(kOmega * t), kAmplitude * kOmega * std::cos(kOmega * t),
           -kAmplitude * kOmega * kOmega * std::sin(kOmega * t)};
  return command;
}

const ObjectState kPuckStart{{0.02, 0.35}, {0.6, 0.4}, 0};
const std::array<wiper::ArmSample, 2> kArmStart{wiper::ArmSample{0.0, kAmplitude * kOmega},
                                                wiper::ArmSample{0.0, kAmplitude * kOmega}};

// One episode of the full world, untimed: the torques its servo applied at
// each step (until it lost the puck) and the impacts it found.
struct Episode {
  std::vector<std::array<double, 2>> torques;
  long impacts = 0;
};
const Episode& full_episode() {
  static const Episode episode = [] {
    RefiningWorld world(PhysicsModel{}, 0.0, kPuckStart, kArmStart);
    std::vector<ImpactRecord> impacts;
    Episode e;
    while (world.lost_reason().empty() && static_cast<long>(e.torques.size()) < kMaxEpisodeSteps) {
      const double t = world.time_s();
      world.step(sinusoid(t), t, impacts);
      e.torques.push_back({world.edge_effort(0), world.edge_effort(1)});
    }
    e.impacts = static_cast<long>(impacts.size());
    return e;
  }();
  return episode;
}

// The bare world's impacts over the same episode, untimed: rising edges of a
// penetrating contact.
long bare_episode_impacts() {
  BareWorld world(PhysicsModel{}, kPuckStart, kArmStart);
  long impacts = 0;
  bool touching = false;
  for (const auto& torques : full_episode().torques) {
    world.step(torques);
    if (world.touching() && !touching) ++impacts;
    touching = world.touching();
  }
  return impacts;
}

void report(benchmark::State& state, long steps, double step_s, long impacts_per_episode) {
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(steps) * step_s, benchmark::Counter::kIsRate);
  state.counters["episode_steps"] = static_cast<double>(full_episode().torques.size());
  state.counters["impacts_per_episode"] = static_cast<double>(impacts_per_episode);
}

void BM_FullWorld(benchmark::State& state) {
  const PhysicsModel model;
  const std::size_t episode = full_episode().torques.size();
  std::vector<ImpactRecord> impacts;
  auto world = std::make_unique<RefiningWorld>(model, 0.0, kPuckStart, kArmStart);
  long steps = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == episode) {
      world = std::make_unique<RefiningWorld>(model, 0.0, kPuckStart, kArmStart);
      impacts.clear();
      k = 0;
    }
    const double t = world->time_s();
    world->step(sinusoid(t), t, impacts);
    ++steps;
    ++k;
  }
  report(state, steps, model.step_s, full_episode().impacts);
}
BENCHMARK(BM_FullWorld);

void BM_BareBullet(benchmark::State& state) {
  const PhysicsModel model;
  const std::vector<std::array<double, 2>>& torques = full_episode().torques;
  auto world = std::make_unique<BareWorld>(model, kPuckStart, kArmStart);
  long steps = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == torques.size()) {
      world = std::make_unique<BareWorld>(model, kPuckStart, kArmStart);
      k = 0;
    }
    world->step(torques[k]);
    ++steps;
    ++k;
  }
  report(state, steps, model.step_s, bare_episode_impacts());
}
BENCHMARK(BM_BareBullet);

}  // namespace
