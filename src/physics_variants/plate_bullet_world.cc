#include "physics_variants/plate_bullet_world.h"

#include "physics/bullet_solver.h"

namespace wiper::physics_variants {

namespace {
// Collision margins far below the bodies' sizes (Bullet's 4 cm default would
// round every face); a sphere's margin is its radius and stays so.
constexpr double kMargin_m = 1e-4;
// At Bullet's 10 iterations the contact and a plate's own dynamics do not
// converge (the Wiper world measured e = 0.687 for 0.7, docs/physics.md).
// Collision groups: the object meets the plates, the plates never meet each
// other (the square wedge's faces reach past the vertex, through each other).
constexpr int kObjectGroup = 1, kPlateGroup = 2;

using physics::to_bt3;
btVector3 axis_vector(int axis) { return axis == 0 ? btVector3(1, 0, 0) : btVector3(0, 1, 0); }
}  // namespace

PlateBulletWorld::PlateBulletWorld(const PlateWorldModel& model, const std::array<double, 2>& positions,
                                   void* owner, btInternalTickCallback pre, btInternalTickCallback post)
    : model_(model),
      configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), configuration_.get())) {
  world_->setGravity(to_bt3(model.gravity_mps2));
  configure_solver();
  make_object();
  for (int i = 0; i < model.plate_count; ++i) make_plate(i, positions[static_cast<std::size_t>(i)]);
  world_->setInternalTickCallback(pre, owner, true);
  world_->setInternalTickCallback(post, owner, false);
}

PlateBulletWorld::~PlateBulletWorld() {
  for (auto& plate : plates_)
    if (plate) world_->removeRigidBody(plate.get());
  world_->removeRigidBody(object_.get());
}

void PlateBulletWorld::configure_solver() { physics::configure_impact_solver(world_->getSolverInfo()); }

void PlateBulletWorld::make_object() {
  const double r = model_.object_radius_m;
  if (model_.shape == ObjectShape::kCylinder) {
    object_shape_ = std::make_unique<btCylinderShapeZ>(btVector3(r, r, model_.object_thickness_m / 2));
    object_shape_->setMargin(kMargin_m);
  } else {
    object_shape_ = std::make_unique<btSphereShape>(r);
  }
  const double inertia = model_.effective_object_inertia();
  btRigidBody::btRigidBodyConstructionInfo info(model_.object_mass_kg, nullptr, object_shape_.get(),
                                                {inertia, inertia, inertia});
  object_ = std::make_unique<btRigidBody>(info);
  // Bullet multiplies the two bodies' values: the plates carry 1, the object the pair's.
  const bool ideal = model_.mode == physics::PhysicsMode::kIdeal;
  object_->setRestitution(model_.contact.restitution);
  object_->setFriction(ideal ? 0.0 : model_.contact.friction);
  // The air cushion (puck) or the guide (ball): the object keeps to its plane or its axis.
  object_->setLinearFactor(model_.planar ? btVector3(1, 1, 0) : btVector3(0, 1, 0));
  object_->setAngularFactor(model_.spins ? btVector3(0, 0, 1) : btVector3(0, 0, 0));
  object_->setDamping(model_.drag_per_s, 0);
  // Speculative contacts (default BT_LARGE_FLOAT) would stop the object at touching, killing e.
  object_->setContactProcessingThreshold(0);
  // Never sleep: an object still an instant at its apex must not freeze.
  object_->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(object_.get(), kObjectGroup, kPlateGroup);
}

void PlateBulletWorld::make_plate(int i, double position_m) {
  const PlateAxisSpec& spec = model_.plates[static_cast<std::size_t>(i)];
  const double half_length = (spec.along_max_m - spec.along_min_m) / 2;
  const btVector3 half = spec.axis == 0 ? btVector3(spec.width_m / 2, half_length, spec.depth_m / 2)
                                        : btVector3(half_length, spec.width_m / 2, spec.depth_m / 2);
  auto& shape = plate_shapes_[static_cast<std::size_t>(i)];
  shape = std::make_unique<btBoxShape>(half);
  shape->setMargin(kMargin_m);
  const bool ideal = model_.mode == physics::PhysicsMode::kIdeal;
  const double mass = ideal ? 0.0 : spec.mass_kg;
  btVector3 inertia(0, 0, 0);
  if (!ideal) shape->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
  auto body = std::make_unique<btRigidBody>(info);
  body->setRestitution(1.0);
  body->setFriction(1.0);
  body->setContactProcessingThreshold(0);  // as the object's: no speculative contacts
  body->setActivationState(DISABLE_DEACTIVATION);
  if (ideal) {
    // Kinematic: infinite mass; PlateWorld imposes its pose and velocity each step.
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  } else {
    // The prismatic joint: the plate moves along its axis only and never turns.
    body->setLinearFactor(axis_vector(spec.axis));
    body->setAngularFactor({0, 0, 0});
  }
  plates_[static_cast<std::size_t>(i)] = std::move(body);
  place_plate(i, position_m, 0.0);
  world_->addRigidBody(&plate(i), kPlateGroup, kObjectGroup);
}

void PlateBulletWorld::place_plate(int i, double position_m, double rate_mps) {
  const PlateAxisSpec& spec = model_.plates[static_cast<std::size_t>(i)];
  const double normal = position_m - spec.width_m / 2;  // the body's centre behind its face
  const double along = (spec.along_min_m + spec.along_max_m) / 2;
  btTransform transform;
  transform.setIdentity();
  transform.setOrigin(spec.axis == 0 ? btVector3(normal, along, 0) : btVector3(along, normal, 0));
  btRigidBody& body = plate(i);
  body.setWorldTransform(transform);
  body.setInterpolationWorldTransform(transform);
  const btVector3 velocity = axis_vector(spec.axis) * rate_mps;
  body.setLinearVelocity(velocity);
  body.setInterpolationLinearVelocity(velocity);
  body.setAngularVelocity({0, 0, 0});
}

double PlateBulletWorld::plate_position(int i) const {
  const PlateAxisSpec& spec = model_.plates[static_cast<std::size_t>(i)];
  return plate(i).getWorldTransform().getOrigin()[spec.axis] + spec.width_m / 2;
}

double PlateBulletWorld::plate_rate(int i) const {
  return plate(i).getLinearVelocity()[model_.plates[static_cast<std::size_t>(i)].axis];
}

int PlateBulletWorld::plate_index(const btCollisionObject* body) const {
  for (int i = 0; i < model_.plate_count; ++i)
    if (body == plates_[static_cast<std::size_t>(i)].get()) return i;
  return -1;
}

void PlateBulletWorld::step(double dt_s) { world_->stepSimulation(dt_s, 1, dt_s); }

}  // namespace wiper::physics_variants
