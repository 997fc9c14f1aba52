#pragma once
// Wedge and planar models shared by the analytic tests: Wiper's table (tilted 15 deg).

#include "analytic/planar_model.h"
#include "analytic/wedge_model.h"
#include "core/units.h"

namespace wiper::analytic::test {

inline WedgeModel wiper_wedge(double theta_deg, double e) {
  WedgeModel model;
  model.theta_rad = deg_to_rad(theta_deg);
  model.restitution = e;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  return model;
}

// The exact planar model (5.1)-(5.2) on the same table: a point puck on one
// pivot by default, the machine with a 3 cm puck and pivots 10 cm apart.
inline PlanarModel wiper_planar(double theta_deg, double e, double pivot_separation_m = 0.0,
                                double puck_radius_m = 0.0, double arm_length_m = 1.2) {
  PlanarModel model;
  model.geometry.theta_rad = deg_to_rad(theta_deg);
  model.geometry.pivot_separation_m = pivot_separation_m;
  model.geometry.puck_radius_m = puck_radius_m;
  model.geometry.edge_length_m = arm_length_m;
  model.restitution = e;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  return model;
}

}  // namespace wiper::analytic::test
