#include "physics/square_wedge_physics_plant.h"

#include <cmath>
#include <numbers>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::physics {

namespace {
const double kCos45 = std::sqrt(0.5);

// Table frame -> world frame (heights along n_r and n_l), and back: the map is
// orthogonal and its own inverse up to the sign of x. It is a reflection
// (n_r x n_l points into the table), so the world is the table's mirror image
// and a turn counter-clockwise in one is clockwise in the other.
Eigen::Vector2d to_world(const Eigen::Vector2d& p) { return {kCos45 * (p.y() - p.x()), kCos45 * (p.x() + p.y())}; }
Eigen::Vector2d to_table(const Eigen::Vector2d& w) { return {kCos45 * (w.y() - w.x()), kCos45 * (w.x() + w.y())}; }
ObjectState to_table(const ObjectState& s) { return {to_table(s.position), to_table(s.velocity), -s.spin_radps}; }

}  // namespace

PlateWorldModel square_wedge_world_model(const SquareWedgePhysicsConfig& c) {
  PlateWorldModel m;
  m.mode = c.mode;
  m.timing = c.timing;
  m.step_s = c.step_s;
  // Gravity (0, -g sin i) in the table plane has the same component along both normals.
  const double along_normals = -kCos45 * c.plane_gravity_mps2();
  m.gravity_mps2 = {along_normals, along_normals, -c.table.g_mps2 * std::cos(c.table.incline_rad)};
  m.shape = ObjectShape::kCylinder;
  m.object_mass_kg = c.puck.mass_kg;
  m.object_radius_m = c.puck.radius_m;
  m.object_thickness_m = c.puck.thickness_m;
  m.object_inertia_kgm2 = c.puck.inertia_kgm2;
  m.planar = true;
  m.spins = true;
  m.drag_per_s = c.table.drag_per_s;
  m.plate_count = 2;
  for (int i = 0; i < 2; ++i) {
    PlateAxisSpec& plate = m.plates[static_cast<std::size_t>(i)];
    plate.axis = i;  // right edge: normal +x; left edge: normal +y
    plate.along_min_m = -c.edge.overlap_m;
    plate.along_max_m = c.edge.length_m;
    plate.width_m = c.edge.width_m;
    plate.depth_m = c.edge.height_m;
    plate.mass_kg = c.edge.mass_kg;
  }
  m.motor = c.motor;
  m.contact = c.contact;
  return m;
}

ObjectState square_wedge_world_start(const SquareWedgePhysicsConfig& c) {
  return {to_world(c.puck_position_m), to_world(c.puck_velocity_mps), -c.puck_spin_radps};
}

SquareWedgePhysicsPlant::SquareWedgePhysicsPlant(const SquareWedgePhysicsConfig& config)
    : RefiningPlant(RefiningWorld(square_wedge_world_model((config.validate(), config)), config.t0_s,
                                  square_wedge_world_start(config), config.edges),
                    SpinSense::kMirrored, true),
      config_(config) {}

PlantConstants SquareWedgePhysicsPlant::nominal_constants() const {
  // g is the table plane's; each axis feels g / sqrt(2). The edges meet at the vertex.
  return constants(PlantKind::kSquareWedge, config_.plane_gravity_mps2(), config_.contact.restitution,
                   deg_to_rad(45.0), 0.0, config_.edge.length_m, config_.edge_min_m, config_.edge_max_m);
}

ObjectState SquareWedgePhysicsPlant::to_plant(const ObjectState& world_state) const { return to_table(world_state); }

std::string SquareWedgePhysicsPlant::lost(const RefiningWorld& world) const {
  const ObjectState s = world.object();
  // The reason's time, built only when the object is lost (this runs every step).
  const auto when = [&world] { return " at t = " + std::to_string(world.time_s()) + " s"; };
  if (!s.position.allFinite() || !s.velocity.allFinite()) return "the puck's state became non-finite" + when();
  for (int i = 0; i < 2; ++i) {
    // Behind the face's line: the centre has crossed the edge's plane.
    if (s.position[i] >= world.edge(i).position) continue;
    const char* name = i == 0 ? "right" : "left";
    const double along = s.position[1 - i];
    const std::string what = along > config_.edge.length_m ? std::string("the puck flew over the tip of the ") + name + " edge"
                   : along < -config_.edge.overlap_m
                       ? std::string("the puck fell out past the lower end of the ") + name + " edge"
                       : std::string("the puck tunnelled through the ") + name + " edge";
    return what + when();
  }
  if (s.position.norm() > config_.escape_distance_m)
    return "the puck flew away, farther than " + format_number(config_.escape_distance_m) +
                   " m from the vertex" + when();
  return "";
}

std::unique_ptr<Plant> make_square_wedge_physics_plant(const SquareWedgePhysicsConfig& config) {
  return std::make_unique<SquareWedgePhysicsPlant>(config);
}

}  // namespace wiper::physics
