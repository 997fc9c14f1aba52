#pragma once
// One step of the return map, from a state x in the coordinates (6.63)
// (orbit_coordinates.h) on the reference edge to the next impact, run by the
// physics plant or by the exact planar model, the arms moving as they were
// commanded in the run being compared (commanded_motion.h). A shot starts the
// puck on the arm as it really is at x's instant (planar_projection.h), and the
// physics plant at the next control tick, the puck flown there along its exact
// parabola, the arms on their commands, with the spin of the reference impact.

#include "analysis/compare/commanded_motion.h"
#include "analysis/compare/orbit_coordinates.h"
#include "analysis/compare/return_map_fit.h"
#include "analytic/planar_model.h"
#include "analytic/wedge_map.h"
#include "physics/physics_plant.h"

namespace wiper::compare {

struct ShotContext {
  physics::PhysicsPlantConfig plant;  // model and arm range (the puck and arms are set per shot)
  const CommandLog* log = nullptr;
  analytic::PlanarModel planar;
  analytic::EdgeMotions motions;      // the commanded motions of `log`
  const OrbitCoordinates* coordinates = nullptr;
  Edge edge = Edge::kRight;           // where every shot starts
  double t_near_s = 0;                // the reference impact: shots start at the instant nearest it
  double spin_radps = 0;              // the puck's spin after the reference impact
};

// The shots fail (ShotResult::ok false, with the reason) when the puck is lost,
// hits the edge it left, or the shot runs past the recorded commands.
ReturnMapShot physics_shot(const ShotContext& context);
ReturnMapShot planar_shot(const ShotContext& context);

}  // namespace wiper::compare
