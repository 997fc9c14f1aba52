#include "physics/plate_world_model.h"

namespace wiper::physics {

Eigen::Vector2d PlateWorldModel::object_gravity() const {
  return {planar ? gravity_mps2.x() : 0.0, gravity_mps2.y()};
}

double PlateWorldModel::plate_gravity(int i) const {
  return gravity_mps2[plates[static_cast<std::size_t>(i)].axis];
}

double PlateWorldModel::effective_object_inertia() const {
  if (object_inertia_kgm2 > 0) return object_inertia_kgm2;
  const double r2 = object_radius_m * object_radius_m;
  return shape == ObjectShape::kCylinder ? 0.5 * object_mass_kg * r2 : 0.4 * object_mass_kg * r2;
}

}  // namespace wiper::physics
