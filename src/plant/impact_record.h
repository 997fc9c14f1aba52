#pragma once
// Ground truth of one impact, for recorders and sensors; never for controllers
// (they see a sensor's detections, sensors/detections.h).
//
//   TrueImpact     what every plant knows of an impact: when, which arm, where
//                  on it, the normal velocities and the arm's own motion
//   ImpactRecord   the same with the object's full state just before and just
//                  after it, from the plants that know it exactly (physics,
//                  exact planar, exact ball, exact square wedge)

#include "plant/object_state.h"

namespace wiper {

struct TrueImpact {
  double t_s = 0;
  int arm = 0;
  double contact_position = 0;         // where on the arm: distance from the pivot [m], or s [m]
  double normal_velocity_before = 0;   // object relative to the arm, toward it (< 0) [m/s]
  double normal_velocity_after = 0;    // after the impact (> 0) [m/s]
  double arm_position = 0;             // intrinsic arm position at the impact
  double arm_velocity = 0;
};

// The object's states at the impact's (refined) instant: `before` as it
// reached the arm, `after` as it left. Both positions are the centre at the
// impact; the analytic objects never turn, so their spin is 0.
struct ImpactRecord {
  TrueImpact truth;
  ObjectState before, after;
};

}  // namespace wiper
