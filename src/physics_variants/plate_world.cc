// PlateWorld (plate_world.h): the step, the plates' servo and the contact scan
// around PlateBulletWorld; the impacts are in plate_impacts.cc.

#include "physics_variants/plate_world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/parameter_error.h"
#include "physics/bullet_solver.h"
#include "physics_variants/plate_world_impl.h"

namespace wiper::physics_variants {

namespace {
using physics::to_2d;
using physics::to_bt;

void pre_tick(btDynamicsWorld* world, btScalar) {
  static_cast<PlateWorld::Impl*>(world->getWorldUserInfo())->before_step();
}
void post_tick(btDynamicsWorld* world, btScalar) {
  static_cast<PlateWorld::Impl*>(world->getWorldUserInfo())->scan_contacts();
}
}  // namespace

PlateWorld::Impl::Impl(const PlateWorldModel& model, double t0_s, const ObjectState& object,
                       const std::array<ArmSample, 2>& plates)
    : model_(model),
      bullet_(model_, {plates[0].position, plates[1].position}, this, pre_tick, post_tick),
      t0_s_(t0_s),
      gravity_(model_.object_gravity()) {
  for (int i = 0; i < model_.plate_count; ++i) {
    ArmSetpoint& s = current_.command.arms[static_cast<std::size_t>(i)];
    s.position = plates[static_cast<std::size_t>(i)].position;
    s.velocity = plates[static_cast<std::size_t>(i)].velocity;
    bullet_.place_plate(i, s.position, s.velocity);
  }
  current_.t0_s = t0_s;
  previous_ = current_;
  set_object(object);
}

double PlateWorld::Impl::time_s() const { return t0_s_ + static_cast<double>(steps_) * model_.step_s; }

void PlateWorld::Impl::set_object(const ObjectState& object) {
  btRigidBody& body = bullet_.object();
  btTransform transform = body.getWorldTransform();
  transform.setOrigin(to_bt(object.position));
  body.setWorldTransform(transform);
  body.setInterpolationWorldTransform(transform);
  // Half a step behind: symplectic Euler then lands on the exact parabola.
  body.setLinearVelocity(to_bt(object.velocity - gravity_ * (model_.step_s / 2)));
  body.setAngularVelocity({0, 0, model_.spins ? object.spin_radps : 0.0});
}

ObjectState PlateWorld::Impl::object() const {
  const btRigidBody& body = bullet_.object();
  Eigen::Vector2d half_step = gravity_ * (model_.step_s / 2);
  for (int i = 0; i < model_.plate_count; ++i)
    if (resting_[static_cast<std::size_t>(i)]) half_step[model_.plates[static_cast<std::size_t>(i)].axis] = 0;
  return {to_2d(body.getWorldTransform().getOrigin()), to_2d(body.getLinearVelocity()) + half_step,
          body.getAngularVelocity().z()};
}

ArmSample PlateWorld::Impl::plate(int i) const {
  if (model_.mode == physics::PhysicsMode::kIdeal)
    return {current_.position(i, time_s()), current_.velocity(i, time_s())};
  return {bullet_.plate_position(i), bullet_.plate_rate(i)};
}

void PlateWorld::Impl::drive_plates() {
  const double t = time_s(), dt = model_.step_s;
  for (int i = 0; i < model_.plate_count; ++i) {
    if (model_.mode == physics::PhysicsMode::kIdeal) {
      // Kinematic plates: Bullet derives their velocity from the pose change, so
      // the pose and the exact rate are imposed here, in the pre-tick callback.
      bullet_.place_plate(i, current_.position(i, t), current_.velocity(i, t));
      continue;
    }
    // A velocity servo that reaches its target rate in one step when the force
    // allows: the command's mean rate over the step plus Kp times the position
    // error, the plate's weight along its axis compensated.
    const LinearMotorSpec& motor = model_.motor;
    const double target_mean_rate = (current_.position(i, t + dt) - current_.position(i, t)) / dt;
    const double error = current_.position(i, t) - bullet_.plate_position(i);
    const double rate = std::clamp(target_mean_rate + motor.servo_gain_per_s * error,
                                   -motor.speed_limit_mps, motor.speed_limit_mps);
    const double mass = model_.plates[static_cast<std::size_t>(i)].mass_kg;
    const double force = std::clamp(mass * ((rate - bullet_.plate_rate(i)) / dt - model_.plate_gravity(i)),
                                    -motor.force_limit_N, motor.force_limit_N);
    btVector3 push(0, 0, 0);
    push[model_.plates[static_cast<std::size_t>(i)].axis] = force;
    bullet_.plate(i).applyCentralForce(push);
    start_.plate_external_dv[static_cast<std::size_t>(i)] = (force / mass + model_.plate_gravity(i)) * dt;
  }
}

void PlateWorld::Impl::before_step() {
  // Bullet's saveKinematicState has just overwritten the kinematic plates' velocities.
  if (model_.mode == physics::PhysicsMode::kIdeal) drive_plates();
}

void PlateWorld::Impl::scan_contacts() {
  physics::scan_arm_contacts(
      *bullet_.world().getDispatcher(),
      [this](const btCollisionObject* body) { return bullet_.plate_index(body); }, contacts_);
}

void PlateWorld::Impl::step(const ArmCommand& command, double command_t0_s,
                            std::vector<ImpactRecord>& impacts) {
  previous_ = current_;
  current_ = {command_t0_s, command};
  start_.t_s = time_s();
  start_.object = object();
  start_.object_internal_velocity = to_2d(bullet_.object().getLinearVelocity());
  for (int i = 0; i < model_.plate_count; ++i) start_.plates[static_cast<std::size_t>(i)] = plate(i);
  if (model_.mode == physics::PhysicsMode::kFull) drive_plates();
  bullet_.step(model_.step_s);
  ++steps_;
  for (int i = 0; i < model_.plate_count; ++i) {
    const physics::ArmContact& contact = contacts_[static_cast<std::size_t>(i)];
    bool& touching = touching_[static_cast<std::size_t>(i)];
    const std::size_t before = impacts.size();
    if (contact.pushing && !touching) touching = handle_impact(i, contact, impacts);
    else touching = touching ? (contact.pushing || contact.near) : false;
    resting_[static_cast<std::size_t>(i)] = contact.pushing && impacts.size() == before;
  }
}

PlateWorld::PlateWorld(const PlateWorldModel& model, double t0_s, const ObjectState& object,
                       const std::array<ArmSample, 2>& plates)
    : impl_(std::make_unique<Impl>(model, t0_s, object, plates)) {}
PlateWorld::~PlateWorld() = default;
void PlateWorld::step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts) {
  impl_->step(command, command_t0_s, impacts);
}
double PlateWorld::time_s() const { return impl_->time_s(); }
ObjectState PlateWorld::object() const { return impl_->object(); }
double PlateWorld::object_yaw_rad() const {
  // The object turns about z only: its rotation is a yaw.
  const btQuaternion q = impl_->bullet_.object().getWorldTransform().getRotation();
  return std::remainder(2.0 * std::atan2(q.z(), q.w()), 2.0 * std::numbers::pi);
}
ArmSample PlateWorld::plate(int i) const { return impl_->plate(i); }
const PlateWorldModel& PlateWorld::model() const { return impl_->model_; }

long whole_steps(double t0_s, double t_end_s, double dt_s) {
  const double steps = (t_end_s - t0_s) / dt_s;
  const double whole = std::round(steps);
  if (!(whole >= 0) || std::abs(steps - whole) > 1e-9 * std::max(1.0, whole))
    throw ParameterError("advance.t_end", format_number(t_end_s) + " s",
                         "time_s() plus a whole number of steps of " + format_number(dt_s) + " s");
  return static_cast<long>(whole);
}

}  // namespace wiper::physics_variants
