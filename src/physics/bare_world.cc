// BareWorld (refining_world.h): the same bodies as RefiningWorld's, made by
// the same code (BulletWorld and the edges' kinematics), stepped with
// nothing of ours: the benchmark's reference for the cost of the servo, the
// scan, the refinement and the lost checks.

#include "physics/internal/bullet_solver.h"
#include "physics/internal/edges.h"

namespace wiper::physics {

struct BareWorld::Impl {
  Impl(std::unique_ptr<Edges> edges, double step_s, const Eigen::Vector3d& gravity, const ObjectBody& body,
       bool filtered, const ObjectState& object, const std::array<ArmSample, 2>& starts)
      : edges_(std::move(edges)), step_s_(step_s), bullet_(gravity, body, filtered) {
    edges_->build(bullet_, {starts[0].position, starts[1].position});
    for (int i = 0; i < edges_->count(); ++i)
      edges_->place(bullet_, i, starts[static_cast<std::size_t>(i)].position,
                    starts[static_cast<std::size_t>(i)].velocity);
    btRigidBody& puck = bullet_.object();
    btTransform transform = puck.getWorldTransform();
    transform.setOrigin(to_bt(object.position));
    puck.setWorldTransform(transform);
    puck.setLinearVelocity(to_bt(object.velocity));
    puck.setAngularVelocity({0, 0, body.spins ? object.spin_radps : 0.0});
  }
  std::unique_ptr<Edges> edges_;
  double step_s_;
  BulletWorld bullet_;
};

BareWorld::BareWorld(const PhysicsModel& model, const ObjectState& puck, const std::array<ArmSample, 2>& arms)
    : impl_(std::make_unique<Impl>(make_hinged_arms(model), model.step_s, bullet_gravity(model), object_body(model),
                                   false, puck, arms)) {}

BareWorld::BareWorld(const PlateWorldModel& model, const ObjectState& object, const std::array<ArmSample, 2>& plates)
    : impl_(std::make_unique<Impl>(make_sliding_plates(model), model.step_s, model.gravity_mps2, object_body(model),
                                   true, object, plates)) {}

BareWorld::~BareWorld() = default;
BareWorld::BareWorld(BareWorld&&) noexcept = default;
BareWorld& BareWorld::operator=(BareWorld&&) noexcept = default;

void BareWorld::step(const std::array<double, 2>& efforts) {
  for (int i = 0; i < impl_->edges_->count(); ++i)
    impl_->edges_->apply_effort(impl_->bullet_, i, efforts[static_cast<std::size_t>(i)]);
  impl_->bullet_.step(impl_->step_s_);
}

bool BareWorld::touching() const {
  btDispatcher& dispatcher = *impl_->bullet_.world().getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    for (int p = 0; p < manifold->getNumContacts(); ++p)
      if (manifold->getContactPoint(p).getDistance() < 0) return true;
  }
  return false;
}

}  // namespace wiper::physics
