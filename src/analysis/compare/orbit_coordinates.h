#pragma once
// The return map's coordinates (6.63) for states of the physics and of the
// exact planar model: after an impact on either edge,
//   x = (omega/g Vr, omega/g Vn, omega^2/(pi g) R, omega t + phi0 - phi_e),
// with the map variables read by planar_projection.h and the last coordinate
// the impact phase's advance on the orbit's phase phi_e of that edge, wrapped
// to (-pi, pi]. On the symmetric period-one orbit every impact, right or left,
// is x* = (x*_1, x*_2, x*_3, 0): one step is the return map, as in
// analytic/return_map.h (whose x_4 is the same phase advance).

#include <Eigen/Core>

#include "analysis/compare/compare_setup.h"
#include "analytic/planar_model.h"
#include "analytic/wedge_map.h"

namespace wiper::compare {

class OrbitCoordinates {
 public:
  OrbitCoordinates(const analytic::PlanarModel& model, const SinusoidOrbit& orbit);

  Eigen::Vector4d of(const analytic::PlanarState& post_impact, Edge edge) const;
  // The map state on `edge` at x; its instant is the one with phase x_4 that
  // lies nearest t_near_s.
  analytic::WedgeMapState state(const Eigen::Vector4d& x, Edge edge, double t_near_s) const;
  // The analytic fixed point x* of the map B~ (return_map.h's coordinates).
  Eigen::Vector4d analytic_fixed_point() const;

 private:
  analytic::PlanarModel model_;
  SinusoidOrbit orbit_;
};

}  // namespace wiper::compare
