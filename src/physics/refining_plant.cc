#include "physics/refining_plant.h"

#include <cmath>

#include "core/units.h"

namespace wiper::physics {

RefiningPlant::RefiningPlant(RefiningWorld world, SpinSense spin, bool checks_lost)
    : world_(std::move(world)), spin_(spin) {
  // Called after construction only (at each step), so the derived plant's lost() is the one run.
  if (checks_lost) world_.set_lost_check([this](const RefiningWorld& w) { return lost(w); });
}

ArmMeasurement RefiningPlant::measure_arms() const {
  ArmMeasurement measurement;
  measurement.t_s = world_.time_s();
  measurement.arm_count = world_.edge_count();
  for (int i = 0; i < world_.edge_count(); ++i) measurement.arms[static_cast<std::size_t>(i)] = world_.edge(i);
  return measurement;
}

PlantConstants RefiningPlant::constants(PlantKind kind, double g_mps2, double restitution, double theta_rad,
                                        double pivot_separation_m, double arm_length_m, double arm_min,
                                        double arm_max) const {
  PlantConstants c;
  c.kind = kind;
  c.arm_count = world_.edge_count();
  c.g_mps2 = g_mps2;
  c.restitution = restitution;
  c.theta_rad = theta_rad;
  c.pivot_separation_m = pivot_separation_m;
  c.arm_length_m = arm_length_m;
  c.arm_min = {arm_min, arm_min};
  c.arm_max = {arm_max, arm_max};
  c.tick_s = world_.step_s();
  return c;
}

PlantSnapshot RefiningPlant::snapshot() const {
  const ObjectState p = to_plant(world_.object());
  PlantSnapshot snapshot;
  snapshot.t_s = world_.time_s();
  snapshot.x_m = p.position.x();
  snapshot.y_m = p.position.y();
  snapshot.vx_mps = p.velocity.x();
  snapshot.vy_mps = p.velocity.y();
  snapshot.spin_rad = spin_rad_;
  snapshot.arm_count = world_.edge_count();
  for (std::size_t i = 0; i < snapshot.arm_position.size(); ++i)
    snapshot.arm_position[i] = static_cast<int>(i) < world_.edge_count() ? world_.edge(static_cast<int>(i)).position
                                                                          : std::nan("");
  return snapshot;
}

void RefiningPlant::to_plant(ImpactRecord& impact) const {
  impact.before = to_plant(impact.before);
  impact.after = to_plant(impact.after);
}

double RefiningPlant::yaw() const {
  const double raw = world_.object_yaw_rad();
  return spin_ == SpinSense::kMirrored ? std::remainder(raw, 2.0 * kPi) : raw;
}

PlantStatus RefiningPlant::advance(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts) {
  const double t0 = world_.time_s();
  const long steps = whole_steps(t0, t_end_s, world_.step_s());
  std::vector<ImpactRecord> fresh;
  for (long k = 0; k < steps && world_.lost_reason().empty(); ++k) {
    if (spin_ == SpinSense::kNone) {
      world_.step(command, t0, fresh);
      continue;
    }
    const double yaw_before = yaw();
    world_.step(command, t0, fresh);
    // One step turns the object by far less than pi: the wrapped difference is the turn.
    const double turn = std::remainder(yaw() - yaw_before, 2.0 * kPi);
    if (spin_ == SpinSense::kMirrored) spin_rad_ -= turn;
    else spin_rad_ += turn;
  }
  for (ImpactRecord impact : fresh) {
    to_plant(impact);
    impacts.push_back(impact.truth);
    records_.push_back(impact);
  }
  return world_.lost_reason().empty() ? PlantStatus::kRunning : PlantStatus::kLost;
}

}  // namespace wiper::physics
