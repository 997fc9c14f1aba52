// PhysicsWorld::Impl's impact refinement and lost-puck checks.
//
// Bullet finds a contact at the start of the step after the one in which the
// puck penetrated, and applies the impulse there. The true impact lies in the
// previous step [t_k - dt, t_k], on the exact parabola through the puck's state
// at t_k; we find it there, and (kCorrected) re-apply the impact at that
// instant and fly the puck exactly to the end of the current step.

#include <cmath>

#include "physics/arm_geometry.h"
#include "physics/bullet_solver.h"
#include "physics/impact_refinement.h"
#include "physics/world_impl.h"

namespace wiper::physics {

namespace {
}  // namespace

ArmSample PhysicsWorld::Impl::arm_at(int arm, double t_s) const {
  if (model_.mode == PhysicsMode::kIdeal) {
    const CommandSegment& used = t_s < current_.t0_s ? previous_ : current_;
    return {used.position(arm, t_s), used.velocity(arm, t_s)};
  }
  // Bullet rotated the arm at its end-of-step rate over the previous step.
  const ArmSample& a = start_.arms[static_cast<std::size_t>(arm)];
  return {a.position + a.velocity * (t_s - start_.t_s), a.velocity};
}

ArmPose PhysicsWorld::Impl::pose_at(int arm, double t_s) const {
  const ArmSample a = arm_at(arm, t_s);
  return arm_pose(model_, arm, a.position, a.velocity);
}

bool PhysicsWorld::Impl::handle_impact(int arm, const ArmContact& contact,
                                       std::vector<ImpactRecord>& impacts) {
  const double dt = model_.step_s, r = model_.puck.radius_m;
  const Flight before{start_.t_s, start_.puck.position, start_.puck.velocity, gravity_};
  const auto gap = [&](double t) { return surface_gap(pose_at(arm, t), before.position_at(t), r); };
  const ArmPose pose_k = pose_at(arm, start_.t_s);
  const Eigen::Vector2d contact_k = start_.puck.position - r * pose_k.normal;
  const double approach_k = -(start_.puck.velocity - pose_k.point_velocity(contact_k)).dot(pose_k.normal);
  if (approach_k < kMinImpactSpeed_mps) return true;  // resting: Bullet handles it
  double t_hit = start_.t_s + std::min(0.0, contact.min_distance_m) / approach_k;
  if (gap(start_.t_s) <= 0) t_hit = refine_instant(gap, start_.t_s - dt, start_.t_s);
  t_hit = std::max(t_hit, start_.t_s - dt);

  const ArmPose pose = pose_at(arm, t_hit);
  const Eigen::Vector2d p = before.position_at(t_hit), v = before.velocity_at(t_hit);
  const Eigen::Vector2d c = p - r * pose.normal;
  const ObjectState bullet_end = puck();
  ImpactRecord impact;
  impact.before = {p, v, start_.puck.spin_radps};
  if (model_.timing == ImpactTiming::kBullet) {
    impact.after = bullet_end;
  } else if (model_.mode == PhysicsMode::kIdeal) {
    impact.after = {p, newton_impact(pose, c, v, model_.contact.restitution), start_.puck.spin_radps};
  } else {
    // Bullet's impulse, scaled to the true approach speed A. Bullet targets a
    // relative velocity change of e A_int + A_seen: its restitution uses the
    // velocity before the step's gravity (A_int), its velocity error the one
    // after (A_seen). The normal impulse is proportional to that change, and the
    // friction impulse (sliding) to the normal one.
    const Eigen::Vector2d u_k = pose_k.point_velocity(contact_k);
    const Eigen::Vector2d seen = start_.puck_internal_velocity + gravity_ * dt;
    const double approach_seen = -(seen - u_k).dot(pose_k.normal);
    const double approach_int = -(start_.puck_internal_velocity - u_k).dot(pose_k.normal);
    const double approach = -(v - pose.point_velocity(c)).dot(pose.normal);
    const double e = model_.contact.restitution;
    const double scale = (1 + e) * approach / (e * approach_int + approach_seen);
    const Eigen::Vector2d dv = to_2d(bullet_.puck().getLinearVelocity()) - seen;
    const double dw = bullet_.puck().getAngularVelocity().z() - start_.puck.spin_radps;
    impact.after = {p, v + scale * dv, start_.puck.spin_radps + scale * dw};
  }
  if (model_.timing == ImpactTiming::kCorrected) {
    const Flight after{t_hit, p, impact.after.velocity, gravity_};
    set_puck({after.position_at(time_s()), after.velocity_at(time_s()), impact.after.spin_radps});
  }
  // The arm's rate after the impact (finite mass: the hit slows it).
  ArmPose pose_post = pose;
  pose_post.ccw_rate_radps = sign_of(arm) * this->arm(arm).velocity;
  TrueImpact& truth = impact.truth;
  truth.t_s = t_hit;
  truth.arm = arm;
  truth.contact_position = (c - pose.pivot).dot(pose.direction);
  truth.normal_velocity_before = (v - pose.point_velocity(c)).dot(pose.normal);
  truth.normal_velocity_after = (impact.after.velocity - pose_post.point_velocity(c)).dot(pose.normal);
  const ArmSample hit = arm_at(arm, t_hit);
  truth.arm_position = hit.position;
  truth.arm_velocity = hit.velocity;
  impacts.push_back(impact);
  return true;
}

void PhysicsWorld::Impl::check_lost() {
  const ObjectState p = puck();
  const double r = model_.puck.radius_m;
  if (!p.position.allFinite() || !p.velocity.allFinite()) {
    lost_reason_ = "the puck's state became non-finite at t = " + std::to_string(time_s()) + " s";
    return;
  }
  if (p.position.y() < -r) {
    lost_reason_ = "the puck fell out of the wedge between the pivots at t = " + std::to_string(time_s()) + " s";
    return;
  }
  for (int i = 0; i < 2; ++i) {
    const ArmSample a = arm(i);
    const ArmPose pose = arm_pose(model_, i, a.position, a.velocity);
    const Eigen::Vector2d rel = p.position - pose.pivot;
    if (rel.dot(pose.normal) >= 0) continue;
    const char* name = i == 0 ? "right" : "left";
    const double along = rel.dot(pose.direction);
    lost_reason_ = along > model_.arm.length_m ? std::string("the puck flew over the tip of the ") + name + " arm"
                   : along < 0 ? std::string("the puck fell out of the wedge past the pivot of the ") + name + " arm"
                               : std::string("the puck tunnelled through the ") + name + " arm";
    lost_reason_ += " at t = " + std::to_string(time_s()) + " s";
    return;
  }
}

}  // namespace wiper::physics
