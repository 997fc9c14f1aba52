// PhysicsWorld (physics_world.h): the step, the servo, the contact scan and
// the impact refinement around BulletWorld.

#include "physics/physics_world.h"

#include <algorithm>
#include <cmath>

#include "physics/arm_geometry.h"
#include "physics/arm_servo.h"
#include "physics/bullet_solver.h"
#include "physics/bullet_world.h"
#include "physics/impact_refinement.h"
#include "physics/world_impl.h"

namespace wiper::physics {

namespace {
void pre_tick(btDynamicsWorld* world, btScalar) {
  static_cast<PhysicsWorld::Impl*>(world->getWorldUserInfo())->before_step();
}
void post_tick(btDynamicsWorld* world, btScalar) {
  static_cast<PhysicsWorld::Impl*>(world->getWorldUserInfo())->scan_contacts();
}
}  // namespace

PhysicsWorld::Impl::Impl(const PhysicsModel& model, double t0_s, const ObjectState& puck,
                         const std::array<ArmSample, 2>& arms)
    : model_((model.validate(), model)),
      bullet_(model_, {arms[0].position, arms[1].position}, this, pre_tick, post_tick),
      t0_s_(t0_s),
      gravity_(0, -model_.plane_gravity_mps2()) {
  for (int i = 0; i < 2; ++i) {
    ArmSetpoint& s = current_.command.arms[static_cast<std::size_t>(i)];
    s.position = arms[static_cast<std::size_t>(i)].position;
    s.velocity = arms[static_cast<std::size_t>(i)].velocity;
    bullet_.place_arm(i, s.position, s.velocity);
  }
  current_.t0_s = t0_s;
  previous_ = current_;
  set_puck(puck);
}

double PhysicsWorld::Impl::time_s() const { return t0_s_ + static_cast<double>(steps_) * model_.step_s; }

void PhysicsWorld::Impl::set_puck(const ObjectState& puck) {
  btRigidBody& body = bullet_.puck();
  btTransform transform = body.getWorldTransform();
  transform.setOrigin(to_bt(puck.position));
  body.setWorldTransform(transform);
  body.setInterpolationWorldTransform(transform);
  // Half a step behind: symplectic Euler then lands on the exact parabola.
  body.setLinearVelocity(to_bt(puck.velocity - gravity_ * (model_.step_s / 2)));
  body.setAngularVelocity({0, 0, puck.spin_radps});
}

ObjectState PhysicsWorld::Impl::puck() const {
  const btRigidBody& body = bullet_.puck();
  return {to_2d(body.getWorldTransform().getOrigin()),
          to_2d(body.getLinearVelocity()) + gravity_ * (model_.step_s / 2),
          body.getAngularVelocity().z()};
}

ArmSample PhysicsWorld::Impl::arm(int i) const {
  if (model_.mode == PhysicsMode::kIdeal)
    return {current_.position(i, time_s()), current_.velocity(i, time_s())};
  return {bullet_.arm_mu(i), bullet_.arm_mu_dot(i)};
}

void PhysicsWorld::Impl::drive_arms() {
  const double t = time_s(), dt = model_.step_s;
  for (int i = 0; i < 2; ++i) {
    if (model_.mode == PhysicsMode::kIdeal) {
      // Kinematic arms: Bullet derives their velocity from the pose change, so the
      // pose and the exact rate are imposed here, in the pre-tick callback.
      bullet_.place_arm(i, current_.position(i, t), current_.velocity(i, t));
      continue;
    }
    if (model_.motor.servo == ServoKind::kTorque) {
      const ArmSetpoint setpoint{current_.position(i, t), current_.velocity(i, t),
                                 current_.command.arms[static_cast<std::size_t>(i)].acceleration};
      const ArmSample measured = arm(i);
      const double torque = servo_torque_Nm(model_, i, measured, setpoint);
      drive_acceleration_[static_cast<std::size_t>(i)] =
          (torque - gravity_hold_torque_Nm(model_, i, measured.position)) / model_.arm_pivot_inertia_kgm2();
      bullet_.hinge(i)->enableAngularMotor(false, 0, 0);
      // Counter-clockwise about the table normal; Bullet clears it after the step.
      bullet_.arm(i).applyTorque({0, 0, sign_of(i) * torque});
      continue;
    }
    const double target_mean_rate = (current_.position(i, t + dt) - current_.position(i, t)) / dt;
    const double error = current_.position(i, t) - bullet_.arm_mu(i);
    const double limit = model_.motor.speed_limit_radps;
    const double rate = std::clamp(target_mean_rate + model_.motor.servo_gain_per_s * error, -limit, limit);
    // The hinge's motor turns the arm counter-clockwise for a positive target.
    bullet_.hinge(i)->enableAngularMotor(true, sign_of(i) * rate, model_.motor.torque_limit_Nm * dt);
  }
}

void PhysicsWorld::Impl::before_step() {
  // Bullet's saveKinematicState has just overwritten the kinematic arms' velocities.
  if (model_.mode == PhysicsMode::kIdeal) drive_arms();
}

void PhysicsWorld::Impl::scan_contacts() {
  scan_arm_contacts(
      *bullet_.world().getDispatcher(), [this](const btCollisionObject* body) { return bullet_.arm_index(body); },
      contacts_);
}

void PhysicsWorld::Impl::step(const ArmCommand& command, double command_t0_s,
                              std::vector<ImpactRecord>& impacts) {
  if (!lost_reason_.empty()) return;
  previous_ = current_;
  current_ = {command_t0_s, command};
  start_.t_s = time_s();
  start_.puck = puck();
  start_.puck_internal_velocity = to_2d(bullet_.puck().getLinearVelocity());
  for (int i = 0; i < 2; ++i) start_.arms[static_cast<std::size_t>(i)] = arm(i);
  if (model_.mode == PhysicsMode::kFull) drive_arms();
  bullet_.step(model_.step_s);
  ++steps_;
  for (int i = 0; i < 2; ++i) {
    const ArmContact& contact = contacts_[static_cast<std::size_t>(i)];
    bool& touching = touching_[static_cast<std::size_t>(i)];
    if (contact.pushing && !touching) touching = handle_impact(i, contact, impacts);
    else touching = touching ? (contact.pushing || contact.near) : false;
  }
  check_lost();
}

PhysicsWorld::PhysicsWorld(const PhysicsModel& model, double t0_s, const ObjectState& puck,
                           const std::array<ArmSample, 2>& arms)
    : impl_(std::make_unique<Impl>(model, t0_s, puck, arms)) {}
PhysicsWorld::~PhysicsWorld() = default;
void PhysicsWorld::step(const ArmCommand& command, double command_t0_s,
                        std::vector<ImpactRecord>& impacts) {
  impl_->step(command, command_t0_s, impacts);
}
double PhysicsWorld::time_s() const { return impl_->time_s(); }
ObjectState PhysicsWorld::puck() const { return impl_->puck(); }
double PhysicsWorld::puck_yaw_rad() const {
  // The puck is locked to the table plane: its rotation is about z only.
  const btQuaternion q = impl_->bullet_.puck().getWorldTransform().getRotation();
  return 2.0 * std::atan2(q.z(), q.w());
}
ArmSample PhysicsWorld::arm(int i) const { return impl_->arm(i); }
double PhysicsWorld::arm_drive_acceleration(int i) const {
  return impl_->drive_acceleration_[static_cast<std::size_t>(i)];
}
const PhysicsModel& PhysicsWorld::model() const { return impl_->model_; }
const std::string& PhysicsWorld::lost_reason() const { return impl_->lost_reason_; }

}  // namespace wiper::physics
