#include "physics_variants/square_wedge_physics_plant.h"

#include <cmath>
#include <numbers>

#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::physics_variants {

namespace {
const double kCos45 = std::sqrt(0.5);

// Table frame -> world frame (heights along n_r and n_l), and back: the map is
// orthogonal and its own inverse up to the sign of x. It is a reflection
// (n_r x n_l points into the table), so the world is the table's mirror image
// and a turn counter-clockwise in one is clockwise in the other.
Eigen::Vector2d to_world(const Eigen::Vector2d& p) { return {kCos45 * (p.y() - p.x()), kCos45 * (p.x() + p.y())}; }
Eigen::Vector2d to_table(const Eigen::Vector2d& w) { return {kCos45 * (w.y() - w.x()), kCos45 * (w.x() + w.y())}; }
ObjectState to_table(const ObjectState& s) { return {to_table(s.position), to_table(s.velocity), -s.spin_radps}; }

const SquareWedgePhysicsConfig& validated(const SquareWedgePhysicsConfig& config) {
  config.validate();
  return config;
}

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
    : config_(validated(config)), world_(square_wedge_world_model(config_), config_.t0_s, square_wedge_world_start(config_), config_.edges) {}

PlantConstants SquareWedgePhysicsPlant::nominal_constants() const {
  PlantConstants constants;
  constants.kind = PlantKind::kSquareWedge;
  constants.arm_count = 2;
  constants.g_mps2 = config_.plane_gravity_mps2();  // table-plane; each axis feels g / sqrt(2)
  constants.restitution = config_.contact.restitution;
  constants.theta_rad = deg_to_rad(45.0);
  constants.pivot_separation_m = 0.0;
  constants.arm_length_m = config_.edge.length_m;
  constants.arm_min = {config_.edge_min_m, config_.edge_min_m};
  constants.arm_max = {config_.edge_max_m, config_.edge_max_m};
  constants.tick_s = config_.step_s;
  return constants;
}

ArmMeasurement SquareWedgePhysicsPlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = world_.time_s();
  measurement.arm_count = 2;
  for (int i = 0; i < 2; ++i) measurement.arms[static_cast<std::size_t>(i)] = world_.plate(i);
  return measurement;
}

ObjectState SquareWedgePhysicsPlant::puck() const { return to_table(world_.object()); }

PlantSnapshot SquareWedgePhysicsPlant::snapshot() const {
  const ObjectState p = puck();
  PlantSnapshot snapshot;
  snapshot.t_s = world_.time_s();
  snapshot.x_m = p.position.x();
  snapshot.y_m = p.position.y();
  snapshot.vx_mps = p.velocity.x();
  snapshot.vy_mps = p.velocity.y();
  snapshot.spin_rad = spin_rad_;
  snapshot.arm_count = 2;
  for (int i = 0; i < 2; ++i) snapshot.arm_position[static_cast<std::size_t>(i)] = world_.plate(i).position;
  return snapshot;
}

PlantStatus SquareWedgePhysicsPlant::advance(double t_end_s, const ArmCommand& command,
                                             std::vector<TrueImpact>& impacts) {
  const double t0 = world_.time_s();
  const long steps = whole_steps(t0, t_end_s, config_.step_s);
  std::vector<ImpactRecord> fresh;
  for (long k = 0; k < steps && lost_reason_.empty(); ++k) {
    const double yaw_before = world_.object_yaw_rad();
    world_.step(command, t0, fresh);
    // One step turns the puck by far less than pi: the wrapped difference is
    // the turn, mirrored back to the table.
    spin_rad_ -= std::remainder(world_.object_yaw_rad() - yaw_before, 2.0 * std::numbers::pi);
    check_lost();
  }
  for (ImpactRecord impact : fresh) {
    impacts.push_back(impact.truth);
    impact.before = to_table(impact.before);
    impact.after = to_table(impact.after);
    records_.push_back(impact);
  }
  return lost_reason_.empty() ? PlantStatus::kRunning : PlantStatus::kLost;
}

void SquareWedgePhysicsPlant::check_lost() {
  const ObjectState s = world_.object();
  // The reason's time, built only when the object is lost (this runs every step).
  const auto when = [this] { return " at t = " + std::to_string(world_.time_s()) + " s"; };
  if (!s.position.allFinite() || !s.velocity.allFinite()) {
    lost_reason_ = "the puck's state became non-finite" + when();
    return;
  }
  for (int i = 0; i < 2; ++i) {
    // Behind the face's line: the centre has crossed the edge's plane.
    if (s.position[i] >= world_.plate(i).position) continue;
    const char* name = i == 0 ? "right" : "left";
    const double along = s.position[1 - i];
    lost_reason_ = along > config_.edge.length_m ? std::string("the puck flew over the tip of the ") + name + " edge"
                   : along < -config_.edge.overlap_m
                       ? std::string("the puck fell out past the lower end of the ") + name + " edge"
                       : std::string("the puck tunnelled through the ") + name + " edge";
    lost_reason_ += when();
    return;
  }
  if (s.position.norm() > config_.escape_distance_m)
    lost_reason_ = "the puck flew away, farther than " + format_number(config_.escape_distance_m) +
                   " m from the vertex" + when();
}

std::unique_ptr<Plant> make_square_wedge_physics_plant(const SquareWedgePhysicsConfig& config) {
  return std::make_unique<SquareWedgePhysicsPlant>(config);
}

}  // namespace wiper::physics_variants
