// SlidingPlates (internal/edges.h): plates that translate along their inward
// normals, each a world axis (plate_world_model.h), so that the impact's
// geometry is one-dimensional along that axis and its instant a closed form.

#include <algorithm>
#include <cmath>

#include "physics/gap_root.h"
#include "physics/internal/bullet_solver.h"
#include "physics/internal/world_impl.h"

namespace wiper::physics {

namespace {

btVector3 axis_vector(int axis) { return axis == 0 ? btVector3(1, 0, 0) : btVector3(0, 1, 0); }

class SlidingPlates final : public Edges {
 public:
  explicit SlidingPlates(const PlateWorldModel& model) : model_(model) {}
  int count() const override { return model_.plate_count; }
  int resting_axis(int i) const override { return spec(i).axis; }

  void build(BulletWorld& bullet, const std::array<double, 2>& positions) override {
    const bool ideal = model_.mode == PhysicsMode::kIdeal;
    for (int i = 0; i < model_.plate_count; ++i) {
      const PlateAxisSpec& s = spec(i);
      const double half_length = (s.along_max_m - s.along_min_m) / 2;
      const btVector3 half = s.axis == 0 ? btVector3(s.width_m / 2, half_length, s.depth_m / 2)
                                         : btVector3(half_length, s.width_m / 2, s.depth_m / 2);
      btCollisionShape* shape = bullet.keep(std::make_unique<btBoxShape>(half));
      shape->setMargin(kMargin_m);
      const double mass = ideal ? 0.0 : s.mass_kg;
      btVector3 inertia(0, 0, 0);
      if (!ideal) shape->calculateLocalInertia(mass, inertia);
      btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
      auto body = std::make_unique<btRigidBody>(info);
      set_edge_defaults(*body, ideal);
      if (!ideal) {
        // The prismatic joint: the plate moves along its axis only and never turns.
        body->setLinearFactor(axis_vector(s.axis));
        body->setAngularFactor({0, 0, 0});
      }
      place_body(*body, i, positions[static_cast<std::size_t>(i)], 0.0);
      bullet.add_edge(i, std::move(body));
    }
  }

  void place(BulletWorld& bullet, int i, double position_m, double rate_mps) const override {
    place_body(bullet.edge(i), i, position_m, rate_mps);
  }

  ArmSample read(const BulletWorld& bullet, int i) const override {
    const PlateAxisSpec& s = spec(i);
    const btRigidBody& body = bullet.edge(i);
    return {body.getWorldTransform().getOrigin()[s.axis] + s.width_m / 2, body.getLinearVelocity()[s.axis]};
  }

  void drive(RefiningWorld::Impl& world, int i) override {
    // A velocity servo that reaches its target rate in one step when the force
    // allows: the command's mean rate over the step plus Kp times the position
    // error, the plate's weight along its axis compensated.
    const double t = world.time_s(), dt = model_.step_s;
    const CommandSegment& current = world.current_;
    const LinearMotorSpec& motor = model_.motor;
    const ArmSample plate = read(world.bullet_, i);
    const double target_mean_rate = (current.position(i, t + dt) - current.position(i, t)) / dt;
    const double error = current.position(i, t) - plate.position;
    const double rate = std::clamp(target_mean_rate + motor.servo_gain_per_s * error, -motor.speed_limit_mps,
                                   motor.speed_limit_mps);
    const double mass = spec(i).mass_kg;
    const double force = std::clamp(mass * ((rate - plate.velocity) / dt - model_.plate_gravity(i)),
                                    -motor.force_limit_N, motor.force_limit_N);
    btVector3 push(0, 0, 0);
    push[spec(i).axis] = force;
    world.bullet_.edge(i).applyCentralForce(push);
    world.drive_[static_cast<std::size_t>(i)].external_dv = (force / mass + model_.plate_gravity(i)) * dt;
    world.drive_[static_cast<std::size_t>(i)].effort = force;
  }

  void apply_effort(BulletWorld& bullet, int i, double force) const override {
    btVector3 push(0, 0, 0);
    push[spec(i).axis] = force;
    bullet.edge(i).applyCentralForce(push);
  }

  double approach_at_start(const RefiningWorld::Impl& world, int i) const override {
    const int k = spec(i).axis;
    return -(world.start_.object.velocity[k] - world.start_.edges[static_cast<std::size_t>(i)].velocity);
  }

  double impact_instant(const RefiningWorld::Impl& world, int i, const ArmContact& contact,
                        double approach_mps) const override {
    const StepStart& start = world.start_;
    const int k = spec(i).axis;
    const double dt = model_.step_s;
    const ArmSample face = plate_at(world, i, start.t_s);
    // The gap from the object's surface to the face, a quadratic in tau = t - t_k.
    const double c0 = start.object.position[k] - model_.object_radius_m - face.position;
    const double c1 = start.object.velocity[k] - face.velocity;
    const double c2 = (world.settings_.gravity[k] - acceleration_before(world, i)) / 2;
    if (c0 <= 0) return start.t_s + closing_root(c0, c1, c2, -dt, 0.0);
    // Bullet saw a contact (within the margins) that the exact gap does not:
    // interpolate its depth at the approach speed.
    return start.t_s + std::max(-dt, std::min(0.0, contact.min_distance_m) / approach_mps);
  }

  Eigen::Vector2d newton(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d&,
                         const Eigen::Vector2d& v) const override {
    const int k = spec(i).axis;
    const double e = model_.contact.restitution;
    const ArmSample face = plate_at(world, i, t_s);
    Eigen::Vector2d v_after = v;
    v_after[k] = face.velocity - e * (v[k] - face.velocity);  // Newton's law (3.5), (5.2)
    return v_after;
  }

  Approaches approaches(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d&,
                        const Eigen::Vector2d& v) const override {
    const StepStart& start = world.start_;
    const int k = spec(i).axis;
    const ArmSample& plate_k = start.edges[static_cast<std::size_t>(i)];
    const double plate_seen = plate_k.velocity + world.drive_[static_cast<std::size_t>(i)].external_dv;
    const Eigen::Vector2d seen = start.object_internal_velocity + world.settings_.gravity * model_.step_s;
    Approaches a;
    a.seen = plate_seen - seen[k];
    a.internal = plate_k.velocity - start.object_internal_velocity[k];
    a.actual = plate_at(world, i, t_s).velocity - v[k];
    return a;
  }

  double rate_after(RefiningWorld::Impl& world, int i, ImpactLaw law, double t_s, double scale) override {
    if (law == ImpactLaw::kBullet) return world.edge(i).velocity;
    const double face_rate = plate_at(world, i, t_s).velocity;
    if (law == ImpactLaw::kNewton) return face_rate;
    // The plate took Bullet's impulse too: scale its share as the object's.
    const int k = spec(i).axis;
    const double plate_seen =
        world.start_.edges[static_cast<std::size_t>(i)].velocity + world.drive_[static_cast<std::size_t>(i)].external_dv;
    btRigidBody& body = world.bullet_.edge(i);
    const double du = body.getLinearVelocity()[k] - plate_seen;
    btVector3 corrected = body.getLinearVelocity();
    corrected[k] += (scale - 1) * du;
    body.setLinearVelocity(corrected);
    return face_rate + scale * du;
  }

  TrueImpact truth(const RefiningWorld::Impl& world, int i, double t_s, const Eigen::Vector2d& p,
                   const Eigen::Vector2d& v, const Eigen::Vector2d& v_after, double rate_after) const override {
    const int k = spec(i).axis;
    const ArmSample face = plate_at(world, i, t_s);
    TrueImpact truth;
    truth.t_s = t_s;
    truth.arm = i;
    truth.contact_position = model_.planar ? p[1 - k] : 0.0;
    truth.normal_velocity_before = v[k] - face.velocity;
    truth.normal_velocity_after = v_after[k] - rate_after;
    truth.arm_position = face.position;
    truth.arm_velocity = face.velocity;
    return truth;
  }

 private:
  PlateWorldModel model_;

  const PlateAxisSpec& spec(int i) const { return model_.plates[static_cast<std::size_t>(i)]; }

  // Puts plate i's face at `position` moving at `rate` along its axis.
  void place_body(btRigidBody& body, int i, double position_m, double rate_mps) const {
    const PlateAxisSpec& s = spec(i);
    const double normal = position_m - s.width_m / 2;  // the body's centre behind its face
    const double along = (s.along_min_m + s.along_max_m) / 2;
    btTransform transform;
    transform.setIdentity();
    transform.setOrigin(s.axis == 0 ? btVector3(normal, along, 0) : btVector3(along, normal, 0));
    body.setWorldTransform(transform);
    body.setInterpolationWorldTransform(transform);
    const btVector3 velocity = axis_vector(s.axis) * rate_mps;
    body.setLinearVelocity(velocity);
    body.setInterpolationLinearVelocity(velocity);
    body.setAngularVelocity({0, 0, 0});
  }

  // The plate during the previous step (the one the impact lies in).
  ArmSample plate_at(const RefiningWorld::Impl& world, int i, double t_s) const {
    if (model_.mode == PhysicsMode::kIdeal)
      return {world.previous_.position(i, t_s), world.previous_.velocity(i, t_s)};
    // Bullet moved the plate at its end-of-step rate over the previous step.
    const ArmSample& a = world.start_.edges[static_cast<std::size_t>(i)];
    return {a.position + a.velocity * (t_s - world.start_.t_s), a.velocity};
  }

  double acceleration_before(const RefiningWorld::Impl& world, int i) const {
    return model_.mode == PhysicsMode::kIdeal ? world.previous_.acceleration(i) : 0.0;
  }
};

}  // namespace

std::unique_ptr<Edges> make_sliding_plates(const PlateWorldModel& model) {
  return std::make_unique<SlidingPlates>(model);
}

ObjectBody object_body(const PlateWorldModel& m) {
  const bool ideal = m.mode == PhysicsMode::kIdeal;
  return {m.shape == ObjectShape::kSphere, m.object_mass_kg, m.object_radius_m, m.object_thickness_m,
          m.effective_object_inertia(), m.contact.restitution, ideal ? 0.0 : m.contact.friction,
          m.planar, m.spins, m.drag_per_s};
}

}  // namespace wiper::physics
