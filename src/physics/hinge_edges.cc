// HingedArms (internal/edges.h): the Wiper machine's arms, boxes that turn on
// hinges about the table's normal, and the geometry of an impact on a turning
// face; the puck's lost checks.

#include <algorithm>
#include <cmath>

#include "physics/arm_geometry.h"
#include "physics/arm_servo.h"
#include "physics/impact_refinement.h"
#include "physics/internal/bullet_solver.h"
#include "physics/internal/world_impl.h"

namespace wiper::physics {

namespace {

class HingedArms final : public Edges {
 public:
  explicit HingedArms(const PhysicsModel& model) : model_(model) {}
  int count() const override { return 2; }
  int resting_axis(int) const override { return -1; }

  void build(BulletWorld& bullet, const std::array<double, 2>& mu) override {
    const ArmSpec& spec = model_.arm;
    btCollisionShape* shape =
        bullet.keep(std::make_unique<btBoxShape>(btVector3(spec.length_m / 2, spec.width_m / 2, spec.height_m / 2)));
    shape->setMargin(kMargin_m);
    const bool ideal = model_.mode == PhysicsMode::kIdeal;
    for (int i = 0; i < 2; ++i) {
      const double mass = ideal ? 0.0 : spec.mass_kg;
      const double izz = spec.effective_inertia_kgm2() + model_.motor.rotor_inertia_kgm2;
      btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape,
                                                    ideal ? btVector3(0, 0, 0) : btVector3(izz, izz, izz));
      auto body = std::make_unique<btRigidBody>(info);
      set_edge_defaults(*body, ideal);
      if (!ideal) {
        body->setAngularFactor({0, 0, 1});  // the hinge's axis, kept exact rather than by constraint
        body->setLinearFactor({1, 1, 0});
      }
      place_body(*body, i, mu[static_cast<std::size_t>(i)], 0.0);
      btRigidBody& arm_body = *body;
      bullet.add_edge(i, std::move(body));
      if (!ideal) {
        const btVector3 pivot_local(-spec.length_m / 2, sign_of(i) * spec.width_m / 2, 0);
        bullet.add_hinge(i, std::make_unique<btHingeConstraint>(arm_body, pivot_local, btVector3(0, 0, 1)));
      }
    }
  }

  void place(BulletWorld& bullet, int i, double mu_rad, double mu_dot_radps) const override {
    place_body(bullet.edge(i), i, mu_rad, mu_dot_radps);
  }

  ArmSample read(const BulletWorld& bullet, int i) const override {
    const btRigidBody& body = bullet.edge(i);
    const btVector3 x_axis = body.getWorldTransform().getBasis().getColumn(0);
    return {mu_of_yaw(model_, i, std::atan2(x_axis.y(), x_axis.x())), sign_of(i) * body.getAngularVelocity().z()};
  }

  void drive(RefiningWorld::Impl& world, int i) override {
    const double t = world.time_s(), dt = model_.step_s;
    const CommandSegment& current = world.current_;
    BulletWorld& bullet = world.bullet_;
    if (model_.motor.servo == ServoKind::kTorque) {
      const ArmSetpoint setpoint{current.position(i, t), current.velocity(i, t),
                                 current.command.arms[static_cast<std::size_t>(i)].acceleration};
      const ArmSample measured = world.edge(i);
      const double torque = servo_torque_Nm(model_, i, measured, setpoint);
      world.drive_[static_cast<std::size_t>(i)].acceleration =
          (torque - gravity_hold_torque_Nm(model_, i, measured.position)) / model_.arm_pivot_inertia_kgm2();
      bullet.hinge(i)->enableAngularMotor(false, 0, 0);
      // Counter-clockwise about the table normal; Bullet clears it after the step.
      bullet.edge(i).applyTorque({0, 0, sign_of(i) * torque});
      world.drive_[static_cast<std::size_t>(i)].effort = sign_of(i) * torque;
      return;
    }
    const double target_mean_rate = (current.position(i, t + dt) - current.position(i, t)) / dt;
    const double error = current.position(i, t) - read(bullet, i).position;
    const double limit = model_.motor.speed_limit_radps;
    const double rate = std::clamp(target_mean_rate + model_.motor.servo_gain_per_s * error, -limit, limit);
    // The hinge's motor turns the arm counter-clockwise for a positive target.
    bullet.hinge(i)->enableAngularMotor(true, sign_of(i) * rate, model_.motor.torque_limit_Nm * dt);
  }

  void apply_effort(BulletWorld& bullet, int i, double torque) const override {
    bullet.hinge(i)->enableAngularMotor(false, 0, 0);
    bullet.edge(i).applyTorque({0, 0, torque});
  }

  double approach_at_start(const RefiningWorld::Impl& world, int i) const override {
    const StepStart& start = world.start_;
    const ArmPose pose_k = pose_at(world, i, start.t_s);
    const Eigen::Vector2d contact_k = start.object.position - model_.puck.radius_m * pose_k.normal;
    return -(start.object.velocity - pose_k.point_velocity(contact_k)).dot(pose_k.normal);
  }

  double impact_instant(const RefiningWorld::Impl& world, int i, const ArmContact& contact,
                        double approach_k) const override {
    const StepStart& start = world.start_;
    const double dt = model_.step_s, r = model_.puck.radius_m;
    const Flight before{start.t_s, start.object.position, start.object.velocity, world.settings_.gravity};
    const auto gap = [&](double t) { return surface_gap(pose_at(world, i, t), before.position_at(t), r); };
    double t_hit = start.t_s + std::min(0.0, contact.min_distance_m) / approach_k;
    if (gap(start.t_s) <= 0) t_hit = refine_instant(gap, start.t_s - dt, start.t_s);
    return std::max(t_hit, start.t_s - dt);
  }

  Eigen::Vector2d newton(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& v) const override {
    const ArmPose pose = pose_at(world, i, t_s);
    return newton_impact(pose, p - model_.puck.radius_m * pose.normal, v, model_.contact.restitution);
  }

  Approaches approaches(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d& p,
                        const Eigen::Vector2d& v) const override {
    const StepStart& start = world.start_;
    const double r = model_.puck.radius_m;
    const ArmPose pose_k = pose_at(world, i, start.t_s);
    const Eigen::Vector2d contact_k = start.object.position - r * pose_k.normal;
    const Eigen::Vector2d u_k = pose_k.point_velocity(contact_k);
    const Eigen::Vector2d seen = start.object_internal_velocity + world.settings_.gravity * model_.step_s;
    const ArmPose pose = pose_at(world, i, t_s);
    const Eigen::Vector2d c = p - r * pose.normal;
    Approaches a;
    a.seen = -(seen - u_k).dot(pose_k.normal);
    a.internal = -(start.object_internal_velocity - u_k).dot(pose_k.normal);
    a.actual = -(v - pose.point_velocity(c)).dot(pose.normal);
    return a;
  }

  // The arm's rate after the impact, whatever the law (finite mass: the hit slows it).
  double rate_after(RefiningWorld::Impl& world, int i, ImpactLaw, double, double) override {
    return world.edge(i).velocity;
  }

  TrueImpact truth(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d& p,
                   const Eigen::Vector2d& v, const Eigen::Vector2d& v_after, double rate_after) const override {
    const ArmPose pose = pose_at(world, i, t_s);
    const Eigen::Vector2d c = p - model_.puck.radius_m * pose.normal;
    ArmPose pose_post = pose;
    pose_post.ccw_rate_radps = sign_of(i) * rate_after;
    TrueImpact truth;
    truth.t_s = t_s;
    truth.arm = i;
    truth.contact_position = (c - pose.pivot).dot(pose.direction);
    truth.normal_velocity_before = (v - pose.point_velocity(c)).dot(pose.normal);
    truth.normal_velocity_after = (v_after - pose_post.point_velocity(c)).dot(pose.normal);
    const ArmSample hit = arm_at(world, i, t_s);
    truth.arm_position = hit.position;
    truth.arm_velocity = hit.velocity;
    return truth;
  }

 private:
  PhysicsModel model_;

  // Puts the arm's body (its inner face through its pivot) at mu with intrinsic rate mu_dot.
  void place_body(btRigidBody& body, int i, double mu_rad, double mu_dot_radps) const {
    const ArmPose pose = arm_pose(model_, i, mu_rad, mu_dot_radps);
    const Eigen::Vector2d centre =
        pose.pivot + pose.direction * (model_.arm.length_m / 2) - pose.normal * (model_.arm.width_m / 2);
    btTransform transform;
    transform.setIdentity();
    transform.setOrigin(to_bt(centre));
    transform.setRotation(btQuaternion(btVector3(0, 0, 1), yaw_of(model_, i, mu_rad)));
    body.setWorldTransform(transform);
    body.setInterpolationWorldTransform(transform);
    const Eigen::Vector2d v = pose.point_velocity(centre);
    body.setLinearVelocity(to_bt(v));
    body.setAngularVelocity({0, 0, pose.ccw_rate_radps});
    body.setInterpolationLinearVelocity(to_bt(v));
    body.setInterpolationAngularVelocity({0, 0, pose.ccw_rate_radps});
  }

  // The arm during the previous step (the one the impact lies in).
  ArmSample arm_at(const RefiningWorld::Impl& world, int i, double t_s) const {
    if (model_.mode == PhysicsMode::kIdeal) {
      const CommandSegment& used = t_s < world.current_.t0_s ? world.previous_ : world.current_;
      return {used.position(i, t_s), used.velocity(i, t_s)};
    }
    // Bullet rotated the arm at its end-of-step rate over the previous step.
    const ArmSample& a = world.start_.edges[static_cast<std::size_t>(i)];
    return {a.position + a.velocity * (t_s - world.start_.t_s), a.velocity};
  }

  ArmPose pose_at(const RefiningWorld::Impl& world, int i, double t_s) const {
    const ArmSample a = arm_at(world, i, t_s);
    return arm_pose(model_, i, a.position, a.velocity);
  }
};

}  // namespace

std::unique_ptr<Edges> make_hinged_arms(const PhysicsModel& model) { return std::make_unique<HingedArms>(model); }

ObjectBody object_body(const PhysicsModel& m) {
  const bool ideal = m.mode == PhysicsMode::kIdeal;
  return {false, m.puck.mass_kg, m.puck.radius_m, m.puck.thickness_m, m.puck.effective_inertia_kgm2(),
          m.contact.restitution, ideal ? 0.0 : m.contact.friction, true, true, m.table.drag_per_s};
}

Eigen::Vector3d bullet_gravity(const PhysicsModel& m) {
  // Table-aligned world: the table is the xy plane, gravity tilted by the incline.
  const double g = m.table.g_mps2, incline = m.table.incline_rad;
  return {0, -g * std::sin(incline), -g * std::cos(incline)};
}

std::string wiper_lost_reason(const PhysicsModel& model, const RefiningWorld& world) {
  const ObjectState p = world.object();
  const double r = model.puck.radius_m;
  const auto when = [&world] { return " at t = " + std::to_string(world.time_s()) + " s"; };
  if (!p.position.allFinite() || !p.velocity.allFinite()) return "the puck's state became non-finite" + when();
  if (p.position.y() < -r) return "the puck fell out of the wedge between the pivots" + when();
  for (int i = 0; i < 2; ++i) {
    const ArmSample a = world.edge(i);
    const ArmPose pose = arm_pose(model, i, a.position, a.velocity);
    const Eigen::Vector2d rel = p.position - pose.pivot;
    if (rel.dot(pose.normal) >= 0) continue;
    const char* name = i == 0 ? "right" : "left";
    const double along = rel.dot(pose.direction);
    const std::string what = along > model.arm.length_m ? std::string("the puck flew over the tip of the ") + name + " arm"
                             : along < 0 ? std::string("the puck fell out of the wedge past the pivot of the ") + name + " arm"
                                         : std::string("the puck tunnelled through the ") + name + " arm";
    return what + when();
  }
  return "";
}

}  // namespace wiper::physics
