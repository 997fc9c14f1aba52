#pragma once
// Wedge models shared by the analytic tests: Wiper's table (tilted 15 deg).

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

}  // namespace wiper::analytic::test
