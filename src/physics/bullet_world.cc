#include "physics/internal/bullet_world.h"

#include "physics/internal/bullet_solver.h"

namespace wiper::physics {

namespace {
// Collision groups of a filtered world: the object meets the edges, the edges
// never meet each other.
constexpr int kObjectGroup = 1, kEdgeGroup = 2;
}  // namespace

BulletWorld::BulletWorld(const Eigen::Vector3d& gravity_mps2, const ObjectBody& object, bool filtered)
    : filtered_(filtered),
      configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), configuration_.get())) {
  world_->setGravity(to_bt3(gravity_mps2));
  configure_impact_solver(world_->getSolverInfo());
  make_object(object);
}

BulletWorld::~BulletWorld() {
  for (auto& hinge : hinges_)
    if (hinge) world_->removeConstraint(hinge.get());
  for (auto& edge : edges_)
    if (edge) world_->removeRigidBody(edge.get());
  world_->removeRigidBody(object_.get());
}

void BulletWorld::set_callbacks(void* owner, btInternalTickCallback pre, btInternalTickCallback post) {
  world_->setInternalTickCallback(pre, owner, true);
  world_->setInternalTickCallback(post, owner, false);
}

void BulletWorld::make_object(const ObjectBody& spec) {
  const double r = spec.radius_m;
  btCollisionShape* shape = nullptr;
  if (spec.sphere) {
    shape = keep(std::make_unique<btSphereShape>(r));
  } else {
    shape = keep(std::make_unique<btCylinderShapeZ>(btVector3(r, r, spec.thickness_m / 2)));
    shape->setMargin(kMargin_m);
  }
  const double inertia = spec.inertia_kgm2;
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, shape, {inertia, inertia, inertia});
  object_ = std::make_unique<btRigidBody>(info);
  object_->setRestitution(spec.restitution);
  object_->setFriction(spec.friction);
  // The air cushion (puck) or the guide (ball): the object keeps to its plane or its axis.
  object_->setLinearFactor(spec.planar ? btVector3(1, 1, 0) : btVector3(0, 1, 0));
  object_->setAngularFactor(spec.spins ? btVector3(0, 0, 1) : btVector3(0, 0, 0));
  object_->setDamping(spec.drag_per_s, 0);
  // Speculative contacts (default BT_LARGE_FLOAT) would stop the object at touching, killing e.
  object_->setContactProcessingThreshold(0);
  // Never sleep: an object still an instant at its apex must not freeze.
  object_->setActivationState(DISABLE_DEACTIVATION);
  if (filtered_) world_->addRigidBody(object_.get(), kObjectGroup, kEdgeGroup);
  else world_->addRigidBody(object_.get());
}

btCollisionShape* BulletWorld::keep(std::unique_ptr<btCollisionShape> shape) {
  shapes_.push_back(std::move(shape));
  return shapes_.back().get();
}

void BulletWorld::add_edge(int i, std::unique_ptr<btRigidBody> body) {
  auto& slot = edges_[static_cast<std::size_t>(i)];
  slot = std::move(body);
  if (filtered_) world_->addRigidBody(slot.get(), kEdgeGroup, kObjectGroup);
  else world_->addRigidBody(slot.get());
}

void BulletWorld::add_hinge(int i, std::unique_ptr<btHingeConstraint> hinge) {
  world_->addConstraint(hinge.get(), true);  // no collision between the arm and its pivot
  hinges_[static_cast<std::size_t>(i)] = std::move(hinge);
}

int BulletWorld::edge_index(const btCollisionObject* body) const {
  for (int i = 0; i < 2; ++i)
    if (body == edges_[static_cast<std::size_t>(i)].get() && body != nullptr) return i;
  return -1;
}

void BulletWorld::step(double dt_s) { world_->stepSimulation(dt_s, 1, dt_s); }

void set_edge_defaults(btRigidBody& body, bool kinematic) {
  body.setRestitution(1.0);
  body.setFriction(1.0);
  body.setContactProcessingThreshold(0);  // as the object's: no speculative contacts
  body.setActivationState(DISABLE_DEACTIVATION);
  if (kinematic) body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
}

}  // namespace wiper::physics
