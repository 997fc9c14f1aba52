// `wiper run` on the physics variants (the square wedge with sliding edges, the
// ball on a paddle): in ideal mode each must repeat its exact analytic model
// impact for impact, once the object's radius is accounted for.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "run_directory_reading.h"
#include "run_wiper.h"

namespace wiper::test {
namespace {

std::vector<Impact> run_impacts(const std::string& arguments, const std::string& name) {
  const auto dir = fresh_directory(name);
  const CommandResult result = run_wiper("run " + arguments + " --out " + dir.string());
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  auto impacts = true_impacts(dir);
  std::filesystem::remove_all(dir);
  return impacts;
}

// Open loop (the sinusoid (7.1), which ignores impacts), so that the two runs
// receive the same commands. The puck's centre is a radius off each edge:
// (0, sqrt(2) r) from the point model's position in the square wedge.
TEST(WiperRunVariants, IdealSquareWedgeRepeatsTheExactModel) {
  const auto file = fresh_directory("sq-scenario").string() + ".yaml";
  std::ofstream(file) << "name: square-wedge-open-loop\n"
                         "plant: {kind: square-wedge, backend: exact, incline_deg: 15, restitution: 0.8}\n"
                         "controller:\n"
                         "  name: sinusoidal\n"
                         "  parameters: {amplitude_m: 0.02, omega_radps: 6.283185307179586, n: 1,\n"
                         "               phase_shift_rad: 2.199114857512855}\n"
                         "initial: {throw: {position_m: [0, 0.4]}}\n"
                         "stop: {impacts: 25}\n";
  const auto exact = run_impacts(file, "sq-exact");
  char lifted[64];
  std::snprintf(lifted, sizeof lifted, "%.17g", 0.4 + std::sqrt(2.0) * 0.03);
  const auto physics = run_impacts(file + " --set plant.backend=physics --set plant.physics_mode=ideal "
                                   "--set plant.puck_radius_m=0.03 --set 'initial.throw.position_m=[0, " +
                                       lifted + "]'",
                                   "sq-physics");
  std::filesystem::remove(file);
  // 25 impacts: from the 28th the right edge's ball chatters toward rest, which the
  // exact model resolves as resting and the physics as Bullet's contact.
  ASSERT_EQ(exact.size(), 25u);
  ASSERT_EQ(physics.size(), exact.size());
  for (size_t k = 0; k < exact.size(); ++k) {
    EXPECT_EQ(physics[k].arm, exact[k].arm) << "impact " << k + 1;
    EXPECT_NEAR(physics[k].t_s, exact[k].t_s, 1e-6) << "impact " << k + 1;
  }
}

TEST(WiperRunVariants, IdealBallRepeatsTheExactModel) {
  const std::string scenario = bundled("ball_blind_mirror") + " --set stop.impacts=30";
  const auto exact = run_impacts(scenario, "ball-exact");
  const auto physics = run_impacts(scenario + " --set plant.backend=physics --set plant.physics_mode=ideal", "ball-physics");
  ASSERT_EQ(exact.size(), 30u);
  ASSERT_EQ(physics.size(), exact.size());
  for (size_t k = 0; k < exact.size(); ++k) EXPECT_NEAR(physics[k].t_s, exact[k].t_s, 1e-6) << "impact " << k + 1;
}

// Full mode: finite-mass plates recoil, the realised e falls, but the
// blind mirror law still juggles the ball.
TEST(WiperRunVariants, FullBallStillJuggles) {
  const auto physics = run_impacts(bundled("ball_blind_mirror") + " --set stop.impacts=60 --set plant.backend=physics",
                                   "ball-full");
  ASSERT_EQ(physics.size(), 60u);
}

}  // namespace
}  // namespace wiper::test
