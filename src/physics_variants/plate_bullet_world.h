#pragma once
// INTERNAL to src/physics_variants (Bullet types): the one class that owns
// every Bullet object of a plate world (configuration, dispatcher, broadphase,
// solver, world, shapes, bodies) with the settings that make impacts right
// (docs/physics.md, "Settings that matter"). PlateWorld drives it.

#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>

#include "physics_variants/plate_world_model.h"

namespace wiper::physics_variants {

class PlateBulletWorld {
 public:
  // The plates' faces start at `positions`; the callbacks receive `owner` as
  // the world's user info (`pre` before each internal step, `post` after).
  PlateBulletWorld(const PlateWorldModel& model, const std::array<double, 2>& positions, void* owner,
                   btInternalTickCallback pre, btInternalTickCallback post);
  ~PlateBulletWorld();
  PlateBulletWorld(const PlateBulletWorld&) = delete;
  PlateBulletWorld& operator=(const PlateBulletWorld&) = delete;

  // One fixed step: stepSimulation(dt, 1, dt) is one internal step.
  void step(double dt_s);

  btDiscreteDynamicsWorld& world() { return *world_; }
  btRigidBody& object() { return *object_; }
  const btRigidBody& object() const { return *object_; }
  btRigidBody& plate(int i) { return *plates_[static_cast<std::size_t>(i)]; }
  const btRigidBody& plate(int i) const { return *plates_[static_cast<std::size_t>(i)]; }
  int plate_index(const btCollisionObject* body) const;  // -1 if not a plate

  // Puts plate i's face at `position` moving at `rate` along its axis.
  void place_plate(int i, double position_m, double rate_mps);
  double plate_position(int i) const;  // the face's coordinate on the plate's axis
  double plate_rate(int i) const;

 private:
  const PlateWorldModel& model_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<btConvexInternalShape> object_shape_;
  std::array<std::unique_ptr<btBoxShape>, 2> plate_shapes_;
  std::unique_ptr<btRigidBody> object_;
  std::array<std::unique_ptr<btRigidBody>, 2> plates_;

  void configure_solver();
  void make_object();
  void make_plate(int i, double position_m);
};

}  // namespace wiper::physics_variants
