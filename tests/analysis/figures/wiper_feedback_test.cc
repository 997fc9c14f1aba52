// wiper_feedback on the rotational map, beyond Fig. 7.1's settings: the full
// feedback (kappa_fb = 1) settles each new pattern within a few impacts (not
// in two, as Proposition 1 for the ball: (7.6) is the pattern's steady-state
// relation and leaves Vr to converge by itself); kappa_fb = 0.4 trades that
// for a slow, oscillating phase mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/figures/figure_7_1.h"

namespace wiper::figures {
namespace {

double worst_error(const Figure71Result& r, int from, int to) {
  double worst = 0;
  for (const Figure71Point& p : r.points)
    if (p.k >= from && p.k <= to) worst = std::max(worst, std::abs(p.flight_s - p.reference_s));
  return worst;
}

TEST(WiperFeedback, FullFeedbackSettlesEachPatternWithinTenImpacts) {
  Figure71Options o;
  o.kappa_fb = 1.0;
  const Figure71Result r = run_figure_7_1(o);
  ASSERT_EQ(r.outcome, closed_loop::RunOutcome::kCompleted) << r.reason;
  const double p1 = worst_error(r, 13, 48), small = worst_error(r, 60, 88), large = worst_error(r, 100, 130);
  const double switched = worst_error(r, 50, 51);
  std::printf("[measured] kappa_fb = 1: largest flight error %.1e s (period-one, 13-48), %.1e s at "
              "the switch (50-51), %.1e s (0.9/1.1, 60-88), %.1e s (0.8/1.2, 100-130)\n", p1,
              switched, small, large);
  EXPECT_LT(p1, 1e-5);
  EXPECT_GT(switched, 1e-2);
  EXPECT_LT(small, 1e-4);
  EXPECT_LT(large, 1e-4);
}

TEST(WiperFeedback, CatchesAPuckThrownOffTheOrbit) {
  for (double kappa : {0.4, 1.0}) {
    Figure71Options o;
    o.kappa_fb = kappa;
    o.start_Vn_scale = 1.05;  // 5 % too fast: the open-loop sinusoid catches it
    const Figure71Result r = run_figure_7_1(o);
    ASSERT_EQ(r.outcome, closed_loop::RunOutcome::kCompleted) << r.reason;
    const double early = worst_error(r, 12, 29), late = worst_error(r, 30, 48);
    std::printf("[measured] thrown 5 %% fast, kappa_fb = %.1f: largest flight error %.1e s over "
                "impacts 12-29, %.1e s over 30-48; fallbacks %d\n", kappa, early, late,
                r.controller_fallbacks);
    EXPECT_EQ(r.controller_fallbacks, 0);
    EXPECT_LT(late, (kappa == 1.0 ? 1e-4 : 0.5) * early);
  }
}

}  // namespace
}  // namespace wiper::figures
