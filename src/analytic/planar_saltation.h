#pragma once
// The linearisation of the exact planar model (planar_dynamics.h) through its
// impacts, in closed form: the saltation matrices of Filippov/Aizerman-
// Gantmakher theory. The state is extended with time, X = (p, v, t) in R^5, so
// that the flight (5.1) is autonomous and its Jacobian over a flight of
// duration tau is exact and trivial:
//   Phi(tau) = [[I, tau I, 0], [0, I, 0], [0, 0, 1]].
// An impact happens on the surface h(X) = (p - P) . n(t) - r = 0 (the gap to
// the moving arm) and applies the reset R(X) = (p, v+(p, v, t), t) of Newton's
// law (5.2) at the contact point c = p - r n. A perturbation that reaches the
// surface early or late is carried across it by the saltation matrix
//   S = dR/dX + (f+ - dR/dX f-) grad(h)^T / (grad(h) . f-),
// with f- = (v-, g, 1) and f+ = (v+, g, 1) the flight's vector field before and
// after the impact, and grad(h) . f- the relative normal velocity (v- - u(c)) . n
// (nonzero except at a graze, where the linearisation does not exist).
// S Phi(tau) maps a perturbation at the flight's start to one a fixed flow time
// later, just after the impact; the perturbed orbit's own impact (the section
// of a return map, planar_orbit.h) is reached by sliding along the outgoing
// flight back onto the surface, the projection
//   Q = I - f+ grad(h)^T / (grad(h) . f+).
// The Jacobian of a return is Q_k S_k Phi_k ... S_1 Phi_1 between the section's
// lift and projection (planar_projection.h).

#include <Eigen/Core>

#include "analytic/planar_dynamics.h"
#include "analytic/planar_model.h"

namespace wiper::analytic {

using ExtendedMatrix = Eigen::Matrix<double, 5, 5>;  // on (p_x, p_y, v_x, v_y, t)

// Phi(tau): the flight (5.1) over tau seconds, in extended coordinates.
ExtendedMatrix flight_jacobian(double tau_s);

// The saltation matrix of `impact` (an event of status kImpact): its position,
// pre-impact velocity and instant, on its edge, under `motions`.
ExtendedMatrix impact_saltation(const PlanarModel& model, const EdgeMotions& motions,
                                const PlanarEvent& impact);

// Q: a perturbation just after `impact`, at fixed flow time, carried along the
// outgoing flight onto the impact surface h = 0.
ExtendedMatrix onto_impact_surface(const PlanarModel& model, const EdgeMotions& motions,
                                   const PlanarEvent& impact);

}  // namespace wiper::analytic
