// RefiningWorld (refining_world.h): the step, the contact scan, the half-step
// free flight and the impact refinement, written once around BulletWorld and
// the edges' kinematics (internal/edges.h).
//
// Bullet finds a contact at the start of the step after the one in which the
// object penetrated, and applies the impulse there. The true impact lies in
// the previous step [t_k - dt, t_k], on the exact parabola through the
// object's state at t_k; we find it there, and (kCorrected) re-apply the
// impact at that instant and fly the object exactly to the end of the step.

#include "physics/refining_world.h"

#include <algorithm>
#include <cmath>

#include "core/parameter_error.h"
#include "physics/impact_refinement.h"
#include "physics/internal/bullet_solver.h"
#include "physics/internal/world_impl.h"

namespace wiper::physics {

namespace {
void pre_tick(btDynamicsWorld* world, btScalar) {
  static_cast<RefiningWorld::Impl*>(world->getWorldUserInfo())->before_step();
}
void post_tick(btDynamicsWorld* world, btScalar) {
  static_cast<RefiningWorld::Impl*>(world->getWorldUserInfo())->scan_contacts();
}
}  // namespace

RefiningWorld::Impl::Impl(std::unique_ptr<Edges> edges, const WorldSettings& settings,
                          const Eigen::Vector3d& gravity3, const ObjectBody& body, bool filtered,
                          double t0_s, const ObjectState& object, const std::array<ArmSample, 2>& starts)
    : edges_(std::move(edges)), settings_(settings), bullet_(gravity3, body, filtered), t0_s_(t0_s) {
  edges_->build(bullet_, {starts[0].position, starts[1].position});
  bullet_.set_callbacks(this, pre_tick, post_tick);
  for (int i = 0; i < edges_->count(); ++i) {
    ArmSetpoint& s = current_.command.arms[static_cast<std::size_t>(i)];
    s.position = starts[static_cast<std::size_t>(i)].position;
    s.velocity = starts[static_cast<std::size_t>(i)].velocity;
    edges_->place(bullet_, i, s.position, s.velocity);
  }
  current_.t0_s = t0_s;
  previous_ = current_;
  set_object(object);
}

double RefiningWorld::Impl::time_s() const { return t0_s_ + static_cast<double>(steps_) * settings_.step_s; }

void RefiningWorld::Impl::set_object(const ObjectState& object) {
  btRigidBody& body = bullet_.object();
  btTransform transform = body.getWorldTransform();
  transform.setOrigin(to_bt(object.position));
  body.setWorldTransform(transform);
  body.setInterpolationWorldTransform(transform);
  // Half a step behind: symplectic Euler then lands on the exact parabola.
  body.setLinearVelocity(to_bt(object.velocity - settings_.gravity * (settings_.step_s / 2)));
  body.setAngularVelocity({0, 0, settings_.spins ? object.spin_radps : 0.0});
}

ObjectState RefiningWorld::Impl::object() const {
  const btRigidBody& body = bullet_.object();
  Eigen::Vector2d half_step = settings_.gravity * (settings_.step_s / 2);
  for (int i = 0; i < edges_->count(); ++i) {
    const int axis = edges_->resting_axis(i);
    if (axis >= 0 && resting_[static_cast<std::size_t>(i)]) half_step[axis] = 0;
  }
  return {to_2d(body.getWorldTransform().getOrigin()), to_2d(body.getLinearVelocity()) + half_step,
          body.getAngularVelocity().z()};
}

ArmSample RefiningWorld::Impl::edge(int i) const {
  if (ideal()) return {current_.position(i, time_s()), current_.velocity(i, time_s())};
  return edges_->read(bullet_, i);
}

void RefiningWorld::Impl::drive_edges() {
  const double t = time_s();
  for (int i = 0; i < edges_->count(); ++i) {
    if (ideal()) {
      // Kinematic edges: Bullet derives their velocity from the pose change, so
      // the pose and the exact rate are imposed here, in the pre-tick callback.
      edges_->place(bullet_, i, current_.position(i, t), current_.velocity(i, t));
      continue;
    }
    edges_->drive(*this, i);
  }
}

void RefiningWorld::Impl::before_step() {
  // Bullet's saveKinematicState has just overwritten the kinematic edges' velocities.
  if (ideal()) drive_edges();
}

void RefiningWorld::Impl::scan_contacts() {
  scan_arm_contacts(
      *bullet_.world().getDispatcher(), [this](const btCollisionObject* body) { return bullet_.edge_index(body); },
      contacts_);
}

void RefiningWorld::Impl::step(const ArmCommand& command, double command_t0_s,
                               std::vector<ImpactRecord>& impacts) {
  if (!lost_reason_.empty()) return;
  previous_ = current_;
  current_ = {command_t0_s, command};
  start_.t_s = time_s();
  start_.object = object();
  start_.object_internal_velocity = to_2d(bullet_.object().getLinearVelocity());
  for (int i = 0; i < edges_->count(); ++i) start_.edges[static_cast<std::size_t>(i)] = edge(i);
  if (!ideal()) drive_edges();
  bullet_.step(settings_.step_s);
  ++steps_;
  for (int i = 0; i < edges_->count(); ++i) {
    const ArmContact& contact = contacts_[static_cast<std::size_t>(i)];
    bool& touching = touching_[static_cast<std::size_t>(i)];
    const std::size_t before = impacts.size();
    if (contact.pushing && !touching) touching = handle_impact(i, contact, impacts);
    else touching = touching ? (contact.pushing || contact.near) : false;
    resting_[static_cast<std::size_t>(i)] = contact.pushing && impacts.size() == before;
  }
  if (lost_check_) lost_reason_ = lost_check_(*owner_);
}

bool RefiningWorld::Impl::handle_impact(int i, const ArmContact& contact, std::vector<ImpactRecord>& impacts) {
  const double approach_k = edges_->approach_at_start(*this, i);
  if (approach_k < kMinImpactSpeed_mps) return true;  // resting: Bullet handles it
  const double t_hit = edges_->impact_instant(*this, i, contact, approach_k);
  const Eigen::Vector2d& gravity = settings_.gravity;
  const Flight before{start_.t_s, start_.object.position, start_.object.velocity, gravity};
  const Eigen::Vector2d p = before.position_at(t_hit), v = before.velocity_at(t_hit);
  const double spin = start_.object.spin_radps;
  ImpactRecord impact;
  impact.before = {p, v, spin};
  double rate_after = 0;
  if (settings_.timing == ImpactTiming::kBullet) {
    impact.after = object();
    rate_after = edges_->rate_after(*this, i, ImpactLaw::kBullet, t_hit, 1.0);
  } else if (ideal()) {
    impact.after = {p, edges_->newton(*this, i, t_hit, p, v), spin};
    rate_after = edges_->rate_after(*this, i, ImpactLaw::kNewton, t_hit, 1.0);
  } else {
    // Bullet's impulse, scaled to the true approach speed A. Bullet targets a
    // relative velocity change of e A_int + A_seen: its restitution uses the
    // velocities before the step's external forces (A_int), its velocity error
    // the ones after (A_seen). The normal impulse is proportional to that
    // change, the friction impulse (sliding) to the normal one, and both
    // bodies' velocity changes to the impulse.
    const Approaches a = edges_->approaches(*this, i, t_hit, p, v);
    const double e = settings_.restitution;
    const double scale = (1 + e) * a.actual / (e * a.internal + a.seen);
    const Eigen::Vector2d seen = start_.object_internal_velocity + gravity * settings_.step_s;
    const Eigen::Vector2d dv = to_2d(bullet_.object().getLinearVelocity()) - seen;
    const double dw = bullet_.object().getAngularVelocity().z() - spin;
    impact.after = {p, v + scale * dv, spin + scale * dw};
    rate_after = edges_->rate_after(*this, i, ImpactLaw::kScaled, t_hit, scale);
  }
  if (settings_.timing == ImpactTiming::kCorrected) {
    const Flight after{t_hit, p, impact.after.velocity, gravity};
    set_object({after.position_at(time_s()), after.velocity_at(time_s()), impact.after.spin_radps});
  }
  impact.truth = edges_->truth(*this, i, t_hit, p, v, impact.after.velocity, rate_after);
  impacts.push_back(impact);
  return true;
}

namespace {
WorldSettings settings_of(const PhysicsModel& m) {
  return {m.mode, m.timing, m.step_s, m.contact.restitution, Eigen::Vector2d(0.0, -m.plane_gravity_mps2()), true};
}
const PhysicsModel& validated(const PhysicsModel& model) {
  model.validate();
  return model;
}

WorldSettings settings_of(const PlateWorldModel& m) {
  return {m.mode, m.timing, m.step_s, m.contact.restitution, m.object_gravity(), m.spins};
}
}  // namespace

RefiningWorld::RefiningWorld(const PhysicsModel& model, double t0_s, const ObjectState& puck,
                             const std::array<ArmSample, 2>& arms)
    : impl_(std::make_unique<Impl>(make_hinged_arms(validated(model)), settings_of(model), bullet_gravity(model),
                                   object_body(model), false, t0_s, puck, arms)) {
  impl_->owner_ = this;
  set_lost_check([model](const RefiningWorld& world) { return wiper_lost_reason(model, world); });
}

RefiningWorld::RefiningWorld(const PlateWorldModel& model, double t0_s, const ObjectState& object,
                             const std::array<ArmSample, 2>& plates)
    : impl_(std::make_unique<Impl>(make_sliding_plates(model), settings_of(model), model.gravity_mps2,
                                   object_body(model), true, t0_s, object, plates)) {
  impl_->owner_ = this;
}

RefiningWorld::~RefiningWorld() = default;
RefiningWorld::RefiningWorld(RefiningWorld&& other) noexcept : impl_(std::move(other.impl_)) {
  if (impl_) impl_->owner_ = this;
}

void RefiningWorld::step(const ArmCommand& command, double command_t0_s, std::vector<ImpactRecord>& impacts) {
  impl_->step(command, command_t0_s, impacts);
}
double RefiningWorld::time_s() const { return impl_->time_s(); }
double RefiningWorld::step_s() const { return impl_->settings_.step_s; }
int RefiningWorld::edge_count() const { return impl_->edges_->count(); }
ObjectState RefiningWorld::object() const { return impl_->object(); }
double RefiningWorld::object_yaw_rad() const {
  // The object turns about z only: its rotation is a yaw.
  const btQuaternion q = impl_->bullet_.object().getWorldTransform().getRotation();
  return 2.0 * std::atan2(q.z(), q.w());
}
ArmSample RefiningWorld::edge(int i) const { return impl_->edge(i); }
double RefiningWorld::edge_drive_acceleration(int i) const {
  return impl_->drive_[static_cast<std::size_t>(i)].acceleration;
}
double RefiningWorld::edge_effort(int i) const { return impl_->drive_[static_cast<std::size_t>(i)].effort; }
void RefiningWorld::set_lost_check(LostCheck check) { impl_->lost_check_ = std::move(check); }
const std::string& RefiningWorld::lost_reason() const { return impl_->lost_reason_; }

long whole_steps(double t0_s, double t_end_s, double dt_s) {
  const double steps = (t_end_s - t0_s) / dt_s;
  const double whole = std::round(steps);
  if (!(whole >= 0) || std::abs(steps - whole) > 1e-9 * std::max(1.0, whole))
    throw ParameterError("advance.t_end", format_number(t_end_s) + " s",
                         "time_s() plus a whole number of steps of " + format_number(dt_s) + " s");
  return static_cast<long>(whole);
}

}  // namespace wiper::physics
