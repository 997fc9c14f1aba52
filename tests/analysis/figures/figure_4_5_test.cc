// Fig. 4.5: the variability of the blind laws under observer noise (4.24).
#include "analysis/figures/figure_4_5.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/parameter_error.h"

namespace wiper::figures {
namespace {

// The thesis (Section 4.3.2): gamma_dyn gives quasi-zero variance of v/v*,
// gamma = 0 an intermediate one, the blind mirror law and gamma_stat about twice
// as much. Linearised ((4.28)'s velocity row with the noisy v_hat), the error of
// v[k+1] is (e^2 + gamma/g (1+e)^2) times the observer's error nu eps v*, so
// std(v/v*) = |e^2 + gamma/g (1+e)^2| eps / sqrt(3): eps/sqrt(3) for gamma_stat,
// e^2 eps/sqrt(3) for gamma = 0, 0 for gamma_dyn. Seeds 1-3.
TEST(Figure45, OrdersTheLawsAsTheThesisStates) {
  Figure45Options options;
  options.noise_levels = {0.005, 0.05, 0.2};
  options.seeds = 3;
  const std::vector<Figure45Row> rows = figure_4_5(options);
  ASSERT_EQ(rows.size(), 12u);
  std::map<Figure45Law, std::map<double, Figure45Row>> table;
  for (const Figure45Row& row : rows) {
    std::printf("[measured] %-12s eps %.3f: std v/v* %.5f (seed spread %.5f), std g s/v*^2 %.5f, "
                "%d seeds\n", to_string(row.law), row.noise_level, row.std_velocity,
                row.std_velocity_spread, row.std_position, row.seeds);
    EXPECT_EQ(row.failed_runs, 0) << to_string(row.law) << " at " << row.noise_level;
    table[row.law][row.noise_level] = row;
  }
  const double e = options.restitution;
  for (const double eps : options.noise_levels) {
    const double mirror = table[Figure45Law::kBlindMirror][eps].std_velocity;
    const double zero = table[Figure45Law::kGammaZero][eps].std_velocity;
    const double stat = table[Figure45Law::kGammaStat][eps].std_velocity;
    const double dyn = table[Figure45Law::kGammaDyn][eps].std_velocity;
    std::printf("[measured] eps %.3f: gamma_stat / gamma_0 = %.3f, mirror / gamma_0 = %.3f, "
                "gamma_dyn / gamma_0 = %.4f\n", eps, stat / zero, mirror / zero, dyn / zero);
    EXPECT_LT(dyn, 0.05 * zero) << eps;  // quasi-zero
    EXPECT_GT(stat / zero, 1.7) << eps;  // "twice as much variability"
    EXPECT_LT(stat / zero, 2.3) << eps;
    EXPECT_GT(mirror / zero, 1.7) << eps;
    EXPECT_LT(mirror / zero, 2.3) << eps;
    EXPECT_NEAR(stat, eps / std::sqrt(3.0), 0.1 * eps / std::sqrt(3.0)) << eps;
    EXPECT_NEAR(zero, e * e * eps / std::sqrt(3.0), 0.1 * e * e * eps / std::sqrt(3.0)) << eps;
    // "The standard deviation of the impact position does not vary significantly."
    const double position = table[Figure45Law::kGammaZero][eps].std_position;
    for (const auto& [law, by_eps] : table)
      EXPECT_NEAR(by_eps.at(eps).std_position, position, 0.15 * position) << to_string(law);
  }
}

TEST(Figure45, RefusesBadOptions) {
  Figure45Options options;
  options.noise_levels = {1.5};
  EXPECT_THROW(figure_4_5(options), ParameterError);
  options = {};
  options.seeds = 0;
  EXPECT_THROW(figure_4_5(options), ParameterError);
}

}  // namespace
}  // namespace wiper::figures
