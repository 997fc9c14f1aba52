#pragma once
// The closed-form Jacobians that Chapter 6 prints for the wedge-billiard's
// periodic orbits, each both as printed and, where the print disagrees with its
// own map, corrected (re-derived by hand and checked against finite differences
// of the maps in wedge_map.h; docs/theory-notes.md has the record):
//   - (6.13)/(6.14) period-one orbit of the unactuated elastic wedge, map B;
//   - (6.36) M_i, period-two orbit of the elastic wedge with edges at the
//     constant speeds (6.24), map B;
//   - (6.64)/(6.65) period-one orbit of the sinusoidal rotational wedge, map B~;
//   - (6.67) M~_1, M~_2, period-two orbits of the square rotational wedge.
// Coordinates are the thesis's: (dVr, d|Vn|, g/|Vn*| dR) for (6.13),
// (dVr, d|Vn|, g/sqrt(|Vn^r*||Vn^l*|) dR) for (6.36), and (6.63)
//   x = (omega/g dVr, omega/g d|Vn|, omega^2/(pi g) dR, omega dt)
// for the rotational wedge, dt measured from the orbit's impact instant. The
// thesis's |Vn| is the code's intrinsic Vn (positive leaving the edge).

#include <Eigen/Dense>
#include <array>
#include <complex>

#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"

namespace wiper::analytic {

enum class EquationForm {
  kPrinted,    // exactly as the thesis prints it, misprints included
  kCorrected,  // re-derived; agrees with finite differences of the map
};
const char* to_string(EquationForm form);

// (6.13): B at the period-one orbit of the unactuated elastic wedge (e = 1,
// edges at rest). The print is right, so there is no form to choose.
Eigen::Matrix3d linear_period_one_jacobian(double alpha);
// (6.14): its eigenvalues, 1 first, then the pair (complex for alpha < 1).
std::array<std::complex<double>, 3> linear_period_one_eigenvalues(double alpha);

// (6.36): M_i, one step of B at a period-two orbit of the elastic wedge whose
// edges move at the constant speeds (6.24). tau is the ratio of the step's
// landing post-impact |Vn*| to its departing one: M_1 has tau_1 =
// |Vn^r*|/|Vn^l*|, the step that leaves the left edge and lands on the right
// one; M_2 has tau_2 = 1/tau_1. Undefined at alpha = 1 (chi_i divides by
// 1 - alpha^2), where the square wedge's orbits are not a tau family.
Eigen::Matrix3d linear_period_two_step_jacobian(double alpha, double tau, EquationForm form);
// (6.36): M_2 M_1, two steps from a left impact back to a left impact.
Eigen::Matrix3d linear_period_two_jacobian(double alpha, double tau1, EquationForm form);

// (6.64): Gamma' = (1+e)/(1-e) A pi^2 sin(phi*) for the (2m-1, m) period-one
// orbit, A in radians; refuses e = 1 and an amplitude below (6.58)'s minimum.
double rotational_gamma_prime(double alpha, double e, double amplitude_rad, int m);
// (6.64): B~ at the (2m-1, m) period-one orbit of the sinusoidal rotational wedge.
Eigen::Matrix4d rotational_period_one_jacobian(double alpha, double e, double amplitude_rad,
                                               int m, EquationForm form);
// (6.65): its determinant; the corrected value is e for every alpha, A and m.
double rotational_period_one_determinant(double alpha, double e, EquationForm form);

// (6.67): beta for the square wedge's orbit with eta = 2m - 1 and
// nu = 2n - 2m + 1 (so n = (eta + nu)/2).
double square_beta(double e, double amplitude_rad, int eta, int nu, EquationForm form);
// (6.67): M~_1 = square_step_jacobian(e, A, eta, nu, form) is the step that
// leaves the right edge (flight eta pi/omega) and lands on the left one;
// M~_2 = square_step_jacobian(e, A, nu, eta, form) is the step back.
Eigen::Matrix4d square_step_jacobian(double e, double amplitude_rad, int eta, int nu,
                                     EquationForm form);
// (6.66): M~_2 M~_1, from a right impact back to a right impact (theta = 45
// deg, rho = 1), the linearisation of OrbitReturnMap(model, orbit, 2).
Eigen::Matrix4d square_period_two_jacobian(double e, double amplitude_rad, OrbitLabel label,
                                           EquationForm form);

// Finite-difference references, central differences on the maps themselves.
// The Jacobian of `steps` applications of B from `from`, in coordinates
// (Vr, Vn, R_scale R); time is not a coordinate, so the edges' speeds must not
// depend on it (FixedMotion, ConstantRateMotion). Throws std::domain_error if a
// perturbed state leaves the map's domain.
Eigen::Matrix3d linear_map_jacobian_fd(const WedgeModel& model, const EdgeMotions& motions,
                                       const WedgeMapState& from, double R_scale, int steps = 1,
                                       double relative_step = 1e-6);
// The Jacobian of one step of B~ from the impact `from` to the impact `to` (its
// unperturbed image), in the coordinates (6.63) with time measured from
// from.t_s before the step and from to.t_s after it.
Eigen::Matrix4d rotational_step_jacobian_fd(const WedgeModel& model, const EdgeMotions& motions,
                                            const WedgeMapState& from, const WedgeMapState& to,
                                            double omega_radps, double relative_step = 1e-6);

}  // namespace wiper::analytic
