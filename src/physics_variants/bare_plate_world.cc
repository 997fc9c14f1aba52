// BarePlateWorld (plate_world.h): the same bodies and solver settings with
// nothing of ours, the benchmark's reference for the cost of the servo, the
// scan and the refinement.

#include "physics_variants/plate_bullet_world.h"
#include "physics_variants/plate_world.h"

namespace wiper::physics_variants {

namespace {
void no_tick(btDynamicsWorld*, btScalar) {}
}  // namespace

struct BarePlateWorld::Impl {
  Impl(const PlateWorldModel& model, const ObjectState& object, const std::array<double, 2>& positions)
      : model_(model), bullet_(model_, positions, this, no_tick, no_tick) {
    btTransform transform = bullet_.object().getWorldTransform();
    transform.setOrigin({object.position.x(), object.position.y(), 0});
    bullet_.object().setWorldTransform(transform);
    bullet_.object().setLinearVelocity({object.velocity.x(), object.velocity.y(), 0});
  }
  PlateWorldModel model_;
  PlateBulletWorld bullet_;
};

BarePlateWorld::BarePlateWorld(const PlateWorldModel& model, const ObjectState& object,
                               const std::array<double, 2>& plate_positions)
    : impl_(std::make_unique<Impl>(model, object, plate_positions)) {}
BarePlateWorld::~BarePlateWorld() = default;
void BarePlateWorld::step() {
  // A stand under each plate (its weight along its axis, cancelled), so that
  // the plates stay where the object meets them instead of falling away.
  const PlateWorldModel& model = impl_->model_;
  if (model.mode == physics::PhysicsMode::kFull)
    for (int i = 0; i < model.plate_count; ++i) {
      btVector3 stand(0, 0, 0);
      stand[model.plates[static_cast<std::size_t>(i)].axis] =
          -model.plates[static_cast<std::size_t>(i)].mass_kg * model.plate_gravity(i);
      impl_->bullet_.plate(i).applyCentralForce(stand);
    }
  impl_->bullet_.step(model.step_s);
}

}  // namespace wiper::physics_variants
