#pragma once
// INTERNAL to src/physics (Bullet types): the one class that owns every Bullet
// object of the machine (collision configuration, dispatcher, broadphase,
// solver, world, shapes, bodies, hinges) and sets the defaults that matter.
// PhysicsWorld (physics_world.h) drives it; no other header sees Bullet.

#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>

#include "physics/physics_model.h"

namespace wiper::physics {

class BulletWorld {
 public:
  // Builds the world with the arms at intrinsic positions `mu` [rad]. The
  // callbacks receive `owner` as the world's user info; `post` runs after each
  // internal step (the contact scan), `pre` before it.
  BulletWorld(const PhysicsModel& model, const std::array<double, 2>& mu, void* owner,
              btInternalTickCallback pre, btInternalTickCallback post);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  // One fixed step: stepSimulation(dt, 1, dt), so one call is one internal step
  // (Bullet's default is a 60 Hz accumulator with interpolation).
  void step(double dt_s);

  btDiscreteDynamicsWorld& world() { return *world_; }
  btRigidBody& puck() { return *puck_; }
  btRigidBody& arm(int i) { return *arms_[static_cast<std::size_t>(i)]; }
  const btRigidBody& arm(int i) const { return *arms_[static_cast<std::size_t>(i)]; }
  const btRigidBody& puck() const { return *puck_; }
  btHingeConstraint* hinge(int i) { return hinges_[static_cast<std::size_t>(i)].get(); }
  int arm_index(const btCollisionObject* object) const;  // -1 if not an arm

  // Places arm i (its inner face through its pivot) at mu with intrinsic rate mu_dot.
  void place_arm(int i, double mu_rad, double mu_dot_radps);
  // The arm's intrinsic position and rate read from its body.
  double arm_mu(int i) const;
  double arm_mu_dot(int i) const;

 private:
  const PhysicsModel& model_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<btCylinderShapeZ> puck_shape_;
  std::unique_ptr<btBoxShape> arm_shape_;
  std::unique_ptr<btRigidBody> puck_;
  std::array<std::unique_ptr<btRigidBody>, 2> arms_;
  std::array<std::unique_ptr<btHingeConstraint>, 2> hinges_;

  void configure_solver();
  void make_puck();
  void make_arm(int i, double mu_rad);
};

}  // namespace wiper::physics
