#pragma once
// The one-step maps of each model on the coordinates its fixed point is given
// in (analytic/fixed_point_report.h), for the module's return_map() and
// iterate_map():
//   ball, ball-map: (t_s, s_m, v_mps) after an impact -> after the next one,
//     exact flight and impact (3.4)-(3.6) or the small-amplitude map, under the
//     paddle s(t) = A sin(omega t) (3.7);
//   rotational, linear: x = (omega/g Vr, omega/g Vn, omega^2/(pi g) R,
//     omega t - phi_right) (6.63) after a right impact -> after the next right
//     impact of the orbit's pattern: one step of B~ (6.60) or B (6.3) for a
//     symmetric period-one orbit (by its symmetry), two otherwise, with the
//     edges on the orbit's sinusoidal motions (6.62);
//   planar: the same coordinates, the exact planar model's flight (5.1) and
//     impacts (5.2) with the arms on the same motions.

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>

#include "analytic/model_parameters.h"

namespace wiper::python {

class SectionMap {
 public:
  virtual ~SectionMap() = default;
  virtual int dimension() const = 0;
  // The image of x; nullopt when the puck or ball leaves the model (`reason` says how).
  virtual std::optional<Eigen::VectorXd> apply(const Eigen::VectorXd& x,
                                               std::string& reason) const = 0;
};

// Throws ParameterError for parameters the model refuses or an orbit that
// does not exist.
std::unique_ptr<SectionMap> section_map(const analytic::ModelParameters& parameters);

}  // namespace wiper::python
