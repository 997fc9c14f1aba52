#include "runner/impact_states.h"

#include "analytic/plants.h"
#include "physics/physics_plant.h"
#include "physics_variants/ball_physics_plant.h"
#include "physics_variants/square_wedge_physics_plant.h"

namespace wiper::runner {

namespace {

// A physics record: the puck's states before and after, at the refined instant.
template <typename State>
ImpactStates states_of(const TrueImpact& truth, const State& before, const State& after) {
  ImpactStates states;
  states.t_s = truth.t_s;
  states.arm = truth.arm;
  states.x_m = after.position.x();
  states.y_m = after.position.y();
  states.vx_before = before.velocity.x();
  states.vy_before = before.velocity.y();
  states.spin_before = before.spin_radps;
  states.vx_after = after.velocity.x();
  states.vy_after = after.velocity.y();
  states.spin_after = after.spin_radps;
  states.arm_position = truth.arm_position;
  states.arm_velocity = truth.arm_velocity;
  return states;
}

ImpactStates states_of(const analytic::ObjectImpact& impact) {
  ImpactStates states;
  states.t_s = impact.truth.t_s;
  states.arm = impact.truth.arm;
  states.x_m = impact.position.x();
  states.y_m = impact.position.y();
  states.vx_before = impact.velocity_before.x();
  states.vy_before = impact.velocity_before.y();
  states.vx_after = impact.velocity_after.x();
  states.vy_after = impact.velocity_after.y();
  states.arm_position = impact.truth.arm_position;
  states.arm_velocity = impact.truth.arm_velocity;
  return states;
}

template <typename Record>
std::vector<ImpactStates> physics_states(const std::vector<Record>& records) {
  std::vector<ImpactStates> out;
  out.reserve(records.size());
  for (const Record& r : records) out.push_back(states_of(r.truth, r.before, r.after));
  return out;
}

std::vector<ImpactStates> analytic_states(const std::vector<analytic::ObjectImpact>& records) {
  std::vector<ImpactStates> out;
  out.reserve(records.size());
  for (const analytic::ObjectImpact& r : records) out.push_back(states_of(r));
  return out;
}

}  // namespace

std::vector<ImpactStates> recorded_impact_states(const Plant& plant) {
  if (const auto* p = dynamic_cast<const physics::PhysicsPlant*>(&plant)) return physics_states(p->impact_records());
  if (const auto* p = dynamic_cast<const physics_variants::SquareWedgePhysicsPlant*>(&plant))
    return physics_states(p->impact_records());
  if (const auto* p = dynamic_cast<const physics_variants::BallPhysicsPlant*>(&plant))
    return physics_states(p->impact_records());
  if (const auto* p = dynamic_cast<const analytic::PlanarPlant*>(&plant)) return analytic_states(p->impact_records());
  if (const auto* p = dynamic_cast<const analytic::SquareWedgePlant*>(&plant))
    return analytic_states(p->impact_records());
  if (const auto* p = dynamic_cast<const analytic::BallPlant*>(&plant)) return analytic_states(p->impact_records());
  return {};
}

std::vector<const ImpactStates*> states_by_impact(const std::vector<TrueImpact>& impacts,
                                                  const std::vector<ImpactStates>& states) {
  std::vector<const ImpactStates*> out;
  out.reserve(impacts.size());
  std::vector<bool> taken(states.size(), false);
  std::size_t next = 0;
  for (const TrueImpact& impact : impacts) {
    // Both lists are in time order: records no true impact has are passed over,
    // and impacts at one instant (both arms at once) pair by arm.
    while (next < states.size() && states[next].t_s < impact.t_s) ++next;
    const ImpactStates* found = nullptr;
    for (std::size_t j = next; j < states.size() && states[j].t_s == impact.t_s; ++j) {
      if (taken[j] || states[j].arm != impact.arm) continue;
      taken[j] = true;
      found = &states[j];
      break;
    }
    out.push_back(found);
  }
  return out;
}

}  // namespace wiper::runner
