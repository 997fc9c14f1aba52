#pragma once
// `wiper analytic fixed-point` and the Python module's fixed_point(): an
// orbit's fixed point, its characteristic quantities with their thesis
// equations, the Jacobian of its return map, the eigenvalues and the verdict.
//
// The fixed point and Jacobian are, per model:
//   ball, ball-map: the state after impact (t_s, s_m, v_mps) of the period-n
//     orbit (3.7); the Jacobian of one step in the scaled coordinates of (4.1),
//     ((omega/g) dv, omega dt), by central differences of the exact model
//     (ball) or of the small-amplitude map (ball-map);
//   rotational, linear: the right impact in the coordinates of (6.63),
//     (omega/g Vr, omega/g Vn, omega^2/(pi g) R, omega t - phi_right); the
//     Jacobian of the return map of B~ (6.60) or B (6.3) (one step for a
//     symmetric period-one orbit, two otherwise), by central differences;
//   planar: the exact model's own fixed point (5.1)-(5.2), Newton on P(x) - x
//     in the same coordinates, and the Jacobian of its return map P.

#include "analytic/analytic_report.h"
#include "analytic/model_parameters.h"

namespace wiper::analytic {

// Throws ParameterError for parameters the model refuses or an orbit that does
// not exist.
AnalyticReport fixed_point_report(const ModelParameters& parameters);

AnalyticReport ball_fixed_point_report(const ModelParameters& parameters);
AnalyticReport wedge_fixed_point_report(const ModelParameters& parameters);
AnalyticReport planar_fixed_point_report(const ModelParameters& parameters);

}  // namespace wiper::analytic
