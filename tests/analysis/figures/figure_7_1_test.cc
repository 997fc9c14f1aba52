// Fig. 7.1 on the rotational map: wiper_feedback tracks the reference flight
// times (period-one, then the small and the large period-two) through the
// ideal sensor, with the amplitude as quoted (A = 9 deg) and the gamma_dyn one.
#include "analysis/figures/figure_7_1.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace wiper::figures {
namespace {

void print(const char* label, const Figure71Result& r) {
  std::printf("[measured] %s: A = %.3f deg, %s, fallbacks %d, max |mu| at closed-loop impacts "
              "%.1e rad; impact acceleration R mu_ddot/alpha %.4f m/s^2 (orbit %.4f, gamma_dyn "
              "%.4f)\n", label, r.amplitude_deg, to_string(r.outcome), r.controller_fallbacks,
              r.max_abs_impact_angle_rad, r.impact_acceleration_mps2, r.predicted_acceleration_mps2,
              r.gamma_dyn_mps2);
  for (const Figure71Segment& s : r.segments)
    std::printf("[measured] %s: impacts %d-%d (%zu-flight pattern), last %d flights: mean error "
                "%+.2e s, RMS %.2e s (%.2e s without the last)\n", label, s.first_impact,
                s.last_impact, s.pattern_s.size(), s.samples, s.mean_error_s, s.rms_error_s,
                s.steady_rms_error_s);
}

class Figure71 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    both_ = new Figure71Comparison(run_figure_7_1_both({}));
    Figure71Options o;
    o.pattern_feedforward = true;
    pattern_ = new Figure71Result(run_figure_7_1(o));
    print("A = 9 deg", both_->quoted);
    print("gamma_dyn", both_->gamma_dyn);
    print("pattern feed-forward", *pattern_);
  }
  static void TearDownTestSuite() {
    delete both_;
    delete pattern_;
  }
  static Figure71Comparison* both_;
  static Figure71Result* pattern_;
};
Figure71Comparison* Figure71::both_ = nullptr;
Figure71Result* Figure71::pattern_ = nullptr;

TEST_F(Figure71, RunsTheWholeScheduleInClosedLoop) {
  for (const Figure71Result* r : {&both_->quoted, &both_->gamma_dyn, pattern_}) {
    EXPECT_EQ(r->outcome, closed_loop::RunOutcome::kCompleted) << r->reason;
    EXPECT_EQ(r->points.size(), 130u);
    EXPECT_EQ(r->controller_fallbacks, 0);
    ASSERT_EQ(r->segments.size(), 3u);
    // (7.4) predicts the map's impacts exactly: the arm is at mu = 0 then.
    EXPECT_LT(r->max_abs_impact_angle_rad, 1e-8);
  }
}

TEST_F(Figure71, PeriodOneIsTracked) {
  const Figure71Segment& p1 = both_->quoted.segments[0];
  // The last flight already anticipates the period-two reference ((7.6) looks
  // two impacts ahead): 3.7 ms; without it the tracking is exact.
  EXPECT_LT(p1.rms_error_s, 1e-3);
  EXPECT_LT(p1.steady_rms_error_s, 1e-5);
}

TEST_F(Figure71, PeriodTwoMismatchGrowsWithItsSizeAsTheThesisReports) {
  // S_dot*, R* kept at their period-one values in (7.8): the (1 - kappa_fb)
  // term pulls both arms toward the period-one rate, so the pattern is reached
  // only in part, by the same fraction for both sizes; the pair's sum (the
  // phase, integral action of (7.6)) is kept: small mean error.
  const Figure71Segment& small = both_->quoted.segments[1];
  const Figure71Segment& large = both_->quoted.segments[2];
  const double T = small.pattern_s[0] / 0.9;
  const double small_fraction = small.rms_error_s / (0.1 * T);
  const double large_fraction = large.rms_error_s / (0.2 * T);
  std::printf("[measured] RMS error / reference half-difference: small period-two %.3f, large %.3f\n",
              small_fraction, large_fraction);
  EXPECT_GT(small_fraction, 0.4);
  EXPECT_LT(small_fraction, 0.7);
  EXPECT_GT(large.rms_error_s, 1.8 * small.rms_error_s);
  EXPECT_LT(std::abs(small.mean_error_s), 5e-3);
  EXPECT_LT(std::abs(large.mean_error_s), 5e-3);
}

TEST_F(Figure71, PatternFeedForwardRemovesTheMismatch) {
  // The thesis's explanation, tested: with the pattern's own steady rate in the
  // (1 - kappa_fb) term the period-two patterns are tracked.
  EXPECT_LT(pattern_->segments[1].steady_rms_error_s, 5e-3);
  EXPECT_LT(pattern_->segments[2].steady_rms_error_s, 5e-3);
}

TEST_F(Figure71, AmplitudeSetsTheImpactAccelerationButNotTheFlightsOnTheMap) {
  const Figure71Result& quoted = both_->quoted;
  const Figure71Result& matched = both_->gamma_dyn;
  EXPECT_NEAR(matched.amplitude_deg, 5.571, 1e-3);
  // Measured from the commanded quadratics (held over each 1 ms tick): within
  // 1 % of the orbit's closed form; A = 9 deg is 5.3 times gamma_dyn.
  EXPECT_NEAR(matched.impact_acceleration_mps2 / matched.gamma_dyn_mps2, 1.0, 0.015);
  EXPECT_NEAR(quoted.impact_acceleration_mps2 / quoted.predicted_acceleration_mps2, 1.0, 0.015);
  EXPECT_GT(quoted.impact_acceleration_mps2 / quoted.gamma_dyn_mps2, 5.0);
  // The map's flight does not depend on the arms and the impacts happen at
  // t_u with mu = 0, where (7.9) fixes the rate whatever A: same flights.
  for (size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(quoted.segments[i].rms_error_s, matched.segments[i].rms_error_s, 1e-5);
}

}  // namespace
}  // namespace wiper::figures
