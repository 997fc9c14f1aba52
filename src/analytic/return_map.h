#pragma once
// The return map of a sinusoidal wedge orbit, in the coordinates of (6.63):
//   x = (omega/g Vr, omega/g Vn, omega^2/(pi g) R, omega t),
// the last one measured from the orbit's impact instant. For a period-one orbit
// one step maps a right impact to a left one, which by the orbit's symmetry is
// again a right impact half a pattern later (the left edge's motion is the
// right edge's shifted by (2m - 1) pi / omega); for a period-two orbit two steps
// bring the puck back to the right edge. Either way the fixed point is x* and
// the Jacobian at x* is the linearised Poincare map (6.63) / (6.66).

#include <Eigen/Dense>

#include "analytic/jacobian.h"
#include "analytic/motion.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"

namespace wiper::analytic {

class OrbitReturnMap {
 public:
  // steps = 1 requires a period-one orbit (n = 2m - 1, rho = 1); steps = 2 works
  // for every orbit.
  OrbitReturnMap(const WedgeModel& model, const SinusoidalOrbit& orbit, int steps);

  Eigen::Vector4d fixed_point() const;
  // Iterates the map; `ok` is false when the puck leaves the map's domain.
  struct Result {
    MapStatus status = MapStatus::kOk;
    Eigen::Vector4d x = Eigen::Vector4d::Zero();
  };
  Result apply(const Eigen::Vector4d& x) const;
  Eigen::Matrix4d jacobian(double relative_step = 1e-6) const;

  WedgeMapState to_state(const Eigen::Vector4d& x) const;
  Eigen::Vector4d from_state(const WedgeMapState& state) const;
  const EdgeMotions& motions() const { return motions_; }
  int steps() const { return steps_; }

 private:
  WedgeModel model_;
  SinusoidalOrbit orbit_;
  int steps_;
  SinusoidalMotion right_, left_;
  EdgeMotions motions_;
  double t_star_;   // the right impact instant of the orbit
  double shift_s_;  // the orbit's time advance over `steps` impacts
};

// The steps of the orbit's return map: 1 for a symmetric period-one orbit
// (rho = 1), 2 otherwise.
int orbit_return_steps(const SinusoidalOrbit& orbit);

// The spectrum of the orbit's linearised return map (orbit_return_steps steps),
// by finite differences.
Spectrum orbit_spectrum(const WedgeModel& model, const SinusoidalOrbit& orbit);

}  // namespace wiper::analytic
