// An oblique impact with Coulomb friction against the closed-form impact model
// of a disc on a (very heavy) wall: stick and slide regimes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/arm_geometry.h"
#include "physics/refining_world.h"

namespace wiper::physics {
namespace {

// Coulomb's impact model for a disc (mass m, inertia I, radius r) on a fixed
// wall: normal impulse (1 + e) m vn; the tangential impulse stops the contact
// point's slip if that needs at most mu times the normal one (stick), else it
// is mu times the normal one (slide).
struct Coulomb {
  double dv_t, dw;
};
Coulomb coulomb(double m, double I, double r, double e, double mu, double vn, double vt, double w,
                double t_sign) {
  const double pn = (1 + e) * m * vn;
  // Contact point velocity along t: v_t + (w z x (-r n)) . t = vt + t_sign * w r.
  const double slip = vt + t_sign * w * r;
  const double stick = slip / (1 / m + r * r / I);
  const double pt = std::abs(stick) <= mu * pn ? stick : std::copysign(mu * pn, slip);
  return {-pt / m, -t_sign * pt * r / I};
}

void check(double mu, double vt) {
  PhysicsModel model;
  model.table.incline_rad = 0;    // gravity would bend the approach
  model.arm.mass_kg = 1e7;        // a fixed wall
  model.contact.friction = mu;
  const ArmPose pose = arm_pose(model, 0, 0.0, 0.0);
  const double r = model.puck.radius_m, vn = 1.0;
  const Eigen::Vector2d start = pose.pivot + 0.3 * pose.direction + (r + 0.0005) * pose.normal;
  const Eigen::Vector2d v = -vn * pose.normal + vt * pose.direction;
  RefiningWorld world(model, 0.0, {start, v, 0.0}, {});
  std::vector<ImpactRecord> impacts;
  for (int k = 0; k < 20; ++k) world.step(ArmCommand{}, world.time_s(), impacts);
  ASSERT_EQ(impacts.size(), 1u);
  const ImpactRecord& hit = impacts[0];
  // The spin moves the contact point (at -r n) along d by t_sign * w * r.
  const Eigen::Vector2d minus_n = -pose.normal;
  const double t_sign = Eigen::Vector2d(-minus_n.y(), minus_n.x()).dot(pose.direction);
  const Coulomb expected = coulomb(model.puck.mass_kg, model.puck.effective_inertia_kgm2(), r,
                                   model.contact.restitution, mu, vn, vt, 0.0, t_sign);
  const double dv_t = (hit.after.velocity - hit.before.velocity).dot(pose.direction);
  const double dw = hit.after.spin_radps - hit.before.spin_radps;
  std::printf("mu=%.2f vt=%.2f: dv_t %.6f (model %.6f), spin %.4f (model %.4f) rad/s\n", mu, vt,
              dv_t, expected.dv_t, dw, expected.dw);
  EXPECT_NEAR(dv_t, expected.dv_t, 0.01 * std::abs(expected.dv_t));
  EXPECT_NEAR(dw, expected.dw, 0.01 * std::abs(expected.dw));
}

TEST(Friction, SlidingImpactMatchesCoulomb) { check(0.1, 1.0); }
TEST(Friction, StickingImpactMatchesCoulomb) { check(0.8, 0.3); }

}  // namespace
}  // namespace wiper::physics
