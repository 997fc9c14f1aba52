// The least-squares linearisation on maps whose answer is known.
#include "analysis/compare/return_map_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace wiper::compare {
namespace {

// An affine map with a known fixed point and Jacobian.
struct AffineMap {
  Eigen::Matrix4d a;
  Eigen::Vector4d fixed;
  ShotResult operator()(const Eigen::Vector4d& x) const { return {true, "", fixed + a * (x - fixed)}; }
};

AffineMap example() {
  AffineMap map;
  map.a << 0.5, 0.2, 0.0, -0.1,  //
      -0.3, 0.4, 0.1, 0.0,      //
      0.0, 0.2, -0.6, 0.3,      //
      0.1, 0.0, 0.2, 0.7;
  map.fixed << 0.1, 1.3, 0.8, 0.0;
  return map;
}

TEST(ReturnMapFit, RecoversAnAffineMapAndItsFixedPoint) {
  const AffineMap map = example();
  const ReturnMapFit fit = fit_return_map(map, map.fixed + Eigen::Vector4d(0.01, -0.02, 0.03, 0.05));
  ASSERT_TRUE(fit.ok) << fit.reason;
  EXPECT_LT((fit.jacobian - map.a).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((fit.fixed_point - map.fixed).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(fit.residual, 1e-12);
  EXPECT_GE(fit.newton_steps, 1);
  EXPECT_LT(fit.fit_residual, 1e-9);  // a linear map leaves nothing to the residual
}

// Curvature shows in the fit's residual and shrinks with the step (O(h)).
TEST(ReturnMapFit, CurvatureShowsInTheResidual) {
  const AffineMap map = example();
  const auto curved = [&map](const Eigen::Vector4d& x) {
    ShotResult r = map(x);
    r.x[0] += 3.0 * (x[1] - map.fixed[1]) * (x[2] - map.fixed[2]);
    return r;
  };
  FitOptions coarse, fine;
  coarse.relative_step = 1e-2;
  fine.relative_step = 1e-3;
  const ReturnMapFit a = fit_return_map(curved, map.fixed, coarse);
  const ReturnMapFit b = fit_return_map(curved, map.fixed, fine);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_NEAR(a.fit_residual / b.fit_residual, 10.0, 1.0);
  EXPECT_LT((b.jacobian - map.a).cwiseAbs().maxCoeff(), 1e-9);  // symmetric steps cancel the curvature
}

TEST(ReturnMapFit, AFailedShotIsReportedNotFitted) {
  const auto lost = [](const Eigen::Vector4d&) { return ShotResult{false, "lost between the pivots", {}}; };
  const ReturnMapFit fit = fit_return_map(lost, Eigen::Vector4d::Ones());
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.reason.find("lost between the pivots"), std::string::npos) << fit.reason;
}

}  // namespace
}  // namespace wiper::compare
