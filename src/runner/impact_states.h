#pragma once
// The object's full state at each true impact, taken from the plants that know
// it exactly, and matched to the run's true impacts for impacts.csv
// (docs/recording.md).
//
//   known    physics (Wiper, square wedge, ball), exact planar, the exact ball
//            and the exact square wedge
//   unknown  the maps (B~ flies the puck in the wedge at rest, the ball map
//            back to the height it left): no record, nan in impacts.csv

#include <vector>

#include "core/plant.h"

namespace wiper::runner {

// In the frame of the plant's snapshots (docs/recording.md): the table plane
// for the wedges, the paddle's axis for the ball. Spin about the table normal,
// counter-clockwise [rad/s]; 0 for the objects that do not turn.
struct ImpactStates {
  double t_s = 0;
  int arm = 0;
  double x_m = 0, y_m = 0;                   // the centre at the impact
  double vx_before = 0, vy_before = 0, spin_before = 0;
  double vx_after = 0, vy_after = 0, spin_after = 0;
  double arm_position = 0, arm_velocity = 0;
};

// Every impact `plant` has recorded with the object's state, in time order;
// empty for a plant that keeps no such record.
std::vector<ImpactStates> recorded_impact_states(const Plant& plant);

// For each true impact, the states recorded for it (the same instant and arm,
// in order), or nullptr when there are none: the two lists need not have the
// same length.
std::vector<const ImpactStates*> states_by_impact(const std::vector<TrueImpact>& impacts,
                                                  const std::vector<ImpactStates>& states);

}  // namespace wiper::runner
