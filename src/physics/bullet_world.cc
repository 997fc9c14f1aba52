#include "physics/bullet_world.h"

#include "physics/bullet_solver.h"

#include <cmath>

#include "physics/arm_geometry.h"

namespace wiper::physics {

namespace {
// Collision margins far below the puck's and arms' sizes: Bullet's 4 cm
// default would exceed the arms' half-width and round every face.
constexpr double kMargin_m = 1e-4;

}  // namespace

BulletWorld::BulletWorld(const PhysicsModel& model, const std::array<double, 2>& mu, void* owner,
                         btInternalTickCallback pre, btInternalTickCallback post)
    : model_(model),
      configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), configuration_.get())) {
  // Table-aligned world: the table is the xy plane, gravity tilted by the incline.
  const double g = model.table.g_mps2, incline = model.table.incline_rad;
  world_->setGravity({0, -g * std::sin(incline), -g * std::cos(incline)});
  configure_solver();
  make_puck();
  for (int i = 0; i < 2; ++i) make_arm(i, mu[static_cast<std::size_t>(i)]);
  world_->setInternalTickCallback(pre, owner, true);
  world_->setInternalTickCallback(post, owner, false);
}

BulletWorld::~BulletWorld() {
  for (auto& hinge : hinges_)
    if (hinge) world_->removeConstraint(hinge.get());
  for (auto& arm : arms_) world_->removeRigidBody(arm.get());
  world_->removeRigidBody(puck_.get());
}

void BulletWorld::configure_solver() { configure_impact_solver(world_->getSolverInfo()); }

void BulletWorld::make_puck() {
  const PuckSpec& spec = model_.puck;
  puck_shape_ = std::make_unique<btCylinderShapeZ>(
      btVector3(spec.radius_m, spec.radius_m, spec.thickness_m / 2));
  puck_shape_->setMargin(kMargin_m);  // see kMargin_m
  const double inertia = spec.effective_inertia_kgm2();
  // The x and y inertias do not matter: the angular factor locks those axes.
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, puck_shape_.get(),
                                                {inertia, inertia, inertia});
  puck_ = std::make_unique<btRigidBody>(info);
  // Bullet multiplies the two bodies' values: the arms carry 1, the puck the pair's.
  const bool ideal = model_.mode == PhysicsMode::kIdeal;
  puck_->setRestitution(model_.contact.restitution);
  puck_->setFriction(ideal ? 0.0 : model_.contact.friction);
  // The air cushion: the puck stays in the table plane and spins only about its normal.
  puck_->setLinearFactor({1, 1, 0});
  puck_->setAngularFactor({0, 0, 1});
  puck_->setDamping(model_.table.drag_per_s, 0);
  // Speculative contacts (default BT_LARGE_FLOAT) would stop the puck at touching, killing e.
  puck_->setContactProcessingThreshold(0);
  // Never sleep: a puck resting an instant at the top of its flight must not freeze.
  puck_->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(puck_.get());
}

void BulletWorld::make_arm(int i, double mu_rad) {
  const ArmSpec& spec = model_.arm;
  if (!arm_shape_) {
    arm_shape_ = std::make_unique<btBoxShape>(
        btVector3(spec.length_m / 2, spec.width_m / 2, spec.height_m / 2));
    arm_shape_->setMargin(kMargin_m);  // see kMargin_m
  }
  const bool ideal = model_.mode == PhysicsMode::kIdeal;
  const double mass = ideal ? 0.0 : spec.mass_kg;
  const double izz = spec.effective_inertia_kgm2() + model_.motor.rotor_inertia_kgm2;
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, arm_shape_.get(),
                                                ideal ? btVector3(0, 0, 0) : btVector3(izz, izz, izz));
  auto body = std::make_unique<btRigidBody>(info);
  body->setRestitution(1.0);
  body->setFriction(1.0);
  body->setContactProcessingThreshold(0);  // as the puck's: no speculative contacts
  body->setActivationState(DISABLE_DEACTIVATION);
  if (ideal) {
    // Kinematic: infinite mass; PhysicsWorld imposes its pose and velocity each step.
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  } else {
    body->setAngularFactor({0, 0, 1});  // the hinge's axis, kept exact rather than by constraint
    body->setLinearFactor({1, 1, 0});
  }
  arms_[static_cast<std::size_t>(i)] = std::move(body);
  place_arm(i, mu_rad, 0.0);
  btRigidBody& arm_body = arm(i);
  world_->addRigidBody(&arm_body);
  if (!ideal) {
    const btVector3 pivot_local(-spec.length_m / 2, sign_of(i) * spec.width_m / 2, 0);
    auto hinge = std::make_unique<btHingeConstraint>(arm_body, pivot_local, btVector3(0, 0, 1));
    world_->addConstraint(hinge.get(), true);
    hinges_[static_cast<std::size_t>(i)] = std::move(hinge);
  }
}

void BulletWorld::place_arm(int i, double mu_rad, double mu_dot_radps) {
  const ArmPose pose = arm_pose(model_, i, mu_rad, mu_dot_radps);
  const Eigen::Vector2d centre =
      pose.pivot + pose.direction * (model_.arm.length_m / 2) - pose.normal * (model_.arm.width_m / 2);
  btTransform transform;
  transform.setIdentity();
  transform.setOrigin(to_bt(centre));
  transform.setRotation(btQuaternion(btVector3(0, 0, 1), yaw_of(model_, i, mu_rad)));
  btRigidBody& body = arm(i);
  body.setWorldTransform(transform);
  body.setInterpolationWorldTransform(transform);
  const Eigen::Vector2d v = pose.point_velocity(centre);
  body.setLinearVelocity(to_bt(v));
  body.setAngularVelocity({0, 0, pose.ccw_rate_radps});
  body.setInterpolationLinearVelocity(to_bt(v));
  body.setInterpolationAngularVelocity({0, 0, pose.ccw_rate_radps});
}

double BulletWorld::arm_mu(int i) const {
  const btVector3 x_axis = arm(i).getWorldTransform().getBasis().getColumn(0);
  return mu_of_yaw(model_, i, std::atan2(x_axis.y(), x_axis.x()));
}

double BulletWorld::arm_mu_dot(int i) const { return sign_of(i) * arm(i).getAngularVelocity().z(); }

int BulletWorld::arm_index(const btCollisionObject* object) const {
  for (int i = 0; i < 2; ++i)
    if (object == arms_[static_cast<std::size_t>(i)].get()) return i;
  return -1;
}

void BulletWorld::step(double dt_s) { world_->stepSimulation(dt_s, 1, dt_s); }

}  // namespace wiper::physics
