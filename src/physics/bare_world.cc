// BareBulletWorld (physics_world.h): the same bodies with nothing of ours, the
// benchmark's reference for the cost of the servo, scan and refinement.

#include "physics/bullet_world.h"
#include "physics/physics_world.h"

namespace wiper::physics {

namespace {
void no_tick(btDynamicsWorld*, btScalar) {}
}  // namespace

struct BareBulletWorld::Impl {
  explicit Impl(const PhysicsModel& model) : model_(model), bullet_(model_, {0, 0}, this, no_tick, no_tick) {
    btTransform transform = bullet_.puck().getWorldTransform();
    transform.setOrigin({0, 0.2, 0});
    bullet_.puck().setWorldTransform(transform);
    for (int i = 0; i < 2; ++i) bullet_.hinge(i)->enableAngularMotor(true, 0, model_.motor.torque_limit_Nm * model_.step_s);
  }
  PhysicsModel model_;
  BulletWorld bullet_;
};

BareBulletWorld::BareBulletWorld(const PhysicsModel& model) : impl_(std::make_unique<Impl>(model)) {}
BareBulletWorld::~BareBulletWorld() = default;
void BareBulletWorld::step() { impl_->bullet_.step(impl_->model_.step_s); }

}  // namespace wiper::physics
