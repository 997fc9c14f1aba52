// PlateWorld::Impl's impacts: the instant inside the step, Newton's law (ideal
// mode) or Bullet's impulse scaled to the true approach speed (full mode).
//
// Bullet finds a contact at the start of the step after the one in which the
// object penetrated, and applies the impulse there. The true impact lies in
// the previous step [t_k - dt, t_k], on the exact parabola through the
// object's state at t_k; we find it there, and (kCorrected) re-apply the
// impact at that instant and fly the object exactly to the end of the step.

#include <algorithm>
#include <cmath>

#include "physics/bullet_solver.h"
#include "physics_variants/gap_root.h"
#include "physics_variants/plate_world_impl.h"

namespace wiper::physics_variants {

namespace {
using physics::to_2d;

struct Parabola {
  double t0_s;
  Eigen::Vector2d position, velocity, acceleration;
  Eigen::Vector2d position_at(double t_s) const {
    const double tau = t_s - t0_s;
    return position + velocity * tau + acceleration * (tau * tau / 2);
  }
  Eigen::Vector2d velocity_at(double t_s) const { return velocity + acceleration * (t_s - t0_s); }
};
}  // namespace

ArmSample PlateWorld::Impl::plate_at(int plate, double t_s) const {
  if (model_.mode == physics::PhysicsMode::kIdeal)
    return {previous_.position(plate, t_s), previous_.velocity(plate, t_s)};
  // Bullet moved the plate at its end-of-step rate over the previous step.
  const ArmSample& a = start_.plates[static_cast<std::size_t>(plate)];
  return {a.position + a.velocity * (t_s - start_.t_s), a.velocity};
}

double PlateWorld::Impl::plate_acceleration_before(int plate) const {
  return model_.mode == physics::PhysicsMode::kIdeal ? previous_.acceleration(plate) : 0.0;
}

double PlateWorld::Impl::impact_instant(int plate, const physics::ArmContact& contact, double approach_mps) const {
  const int k = model_.plates[static_cast<std::size_t>(plate)].axis;
  const double dt = model_.step_s;
  const ArmSample face = plate_at(plate, start_.t_s);
  // The gap from the object's surface to the face, a quadratic in tau = t - t_k.
  const double c0 = start_.object.position[k] - model_.object_radius_m - face.position;
  const double c1 = start_.object.velocity[k] - face.velocity;
  const double c2 = (gravity_[k] - plate_acceleration_before(plate)) / 2;
  if (c0 <= 0) return start_.t_s + closing_root(c0, c1, c2, -dt, 0.0);
  // Bullet saw a contact (within the margins) that the exact gap does not:
  // interpolate its depth at the approach speed.
  return start_.t_s + std::max(-dt, std::min(0.0, contact.min_distance_m) / approach_mps);
}

bool PlateWorld::Impl::handle_impact(int plate, const physics::ArmContact& contact,
                                     std::vector<ImpactRecord>& impacts) {
  const int k = model_.plates[static_cast<std::size_t>(plate)].axis;
  const double dt = model_.step_s, e = model_.contact.restitution;
  const ArmSample plate_k = start_.plates[static_cast<std::size_t>(plate)];
  const double approach_k = -(start_.object.velocity[k] - plate_k.velocity);
  if (approach_k < kMinImpactSpeed_mps) return true;  // resting: Bullet handles it

  const double t_hit = impact_instant(plate, contact, approach_k);
  const Parabola before{start_.t_s, start_.object.position, start_.object.velocity, gravity_};
  const Eigen::Vector2d p = before.position_at(t_hit), v = before.velocity_at(t_hit);
  const ArmSample face = plate_at(plate, t_hit);
  ImpactRecord impact;
  impact.before = {p, v, start_.object.spin_radps};
  double plate_after = face.velocity;  // the plate's rate just after the impact
  if (model_.timing == physics::ImpactTiming::kBullet) {
    impact.after = object();
    plate_after = this->plate(plate).velocity;
  } else if (model_.mode == physics::PhysicsMode::kIdeal) {
    Eigen::Vector2d v_after = v;
    v_after[k] = face.velocity - e * (v[k] - face.velocity);  // Newton's law (3.5), (5.2)
    impact.after = {p, v_after, start_.object.spin_radps};
  } else {
    // Bullet's impulse, scaled to the true approach speed A. Bullet targets a
    // relative velocity change of e A_int + A_seen: its restitution uses the
    // velocities before the step's external forces (A_int), its velocity error
    // the ones after (A_seen: gravity on both, the motor's force on the plate).
    // Both bodies' velocity changes are proportional to the one impulse.
    btRigidBody& plate_body = bullet_.plate(plate);
    const double plate_seen = plate_k.velocity + start_.plate_external_dv[static_cast<std::size_t>(plate)];
    const Eigen::Vector2d seen = start_.object_internal_velocity + gravity_ * dt;
    const double approach_seen = plate_seen - seen[k];
    const double approach_int = plate_k.velocity - start_.object_internal_velocity[k];
    const double approach = face.velocity - v[k];
    const double scale = (1 + e) * approach / (e * approach_int + approach_seen);
    const Eigen::Vector2d dv = to_2d(bullet_.object().getLinearVelocity()) - seen;
    const double dw = bullet_.object().getAngularVelocity().z() - start_.object.spin_radps;
    impact.after = {p, v + scale * dv, start_.object.spin_radps + scale * dw};
    const double du = bullet_.plate_rate(plate) - plate_seen;
    plate_after = face.velocity + scale * du;
    btVector3 corrected = plate_body.getLinearVelocity();
    corrected[k] += (scale - 1) * du;
    plate_body.setLinearVelocity(corrected);
  }
  if (model_.timing == physics::ImpactTiming::kCorrected) {
    const Parabola after{t_hit, p, impact.after.velocity, gravity_};
    set_object({after.position_at(time_s()), after.velocity_at(time_s()), impact.after.spin_radps});
  }
  TrueImpact& truth = impact.truth;
  truth.t_s = t_hit;
  truth.arm = plate;
  truth.contact_position = model_.planar ? p[1 - k] : 0.0;
  truth.normal_velocity_before = v[k] - face.velocity;
  truth.normal_velocity_after = impact.after.velocity[k] - plate_after;
  truth.arm_position = face.position;
  truth.arm_velocity = face.velocity;
  impacts.push_back(impact);
  return true;
}

}  // namespace wiper::physics_variants
