#pragma once
// The period-one orbit of Wiper under the sinusoidal actuation (6.62), n = m = 1,
// computed from a controller's ESTIMATED constants; and the sinusoid that both
// the open-loop law (6.62) and the closed-loop law (7.8) are made of.
//
//   inputs      PlantConstants (estimated e, g, theta), omega [rad/s], A [rad]
//   outputs     |Vn*| (6.55), Vr* = 0 (6.56), R* (6.57), phi* (6.58), the local
//               edge speed S_dot* = (1 - e)/(1 + e) |Vn*| ((6.24) at the orbit),
//               mu_dot* = alpha S_dot*/R* = A omega cos(phi*), the flight pi/omega,
//               and the scaled impact acceleration S_ddot* = R* mu_ddot*/alpha
//   also        gamma_dyn (4.21) and the amplitude whose S_ddot* equals it
//
// Scaled variables as in docs/theory-notes.md: Vn = v_n/sin(theta),
// R = r/cos(theta); the local edge speed at the impact point is S_dot =
// R mu_dot/alpha, so that the normal gravity and the edge's acceleration compare
// in the same units: S_ddot = R mu_ddot/alpha against g (the 1D ball's (4.21)).

#include "core/control_types.h"

namespace wiper::controllers {

struct WiperPeriodOne {
  double alpha = 0;                // tan(theta)
  double omega_radps = 0;
  double amplitude_rad = 0;
  double flight_s = 0;             // pi/omega ((6.44) with m = 1)
  double Vn = 0;                   // (6.55), scaled [m/s]
  double R = 0;                    // (6.57), scaled [m]
  double S_dot = 0;                // (1 - e)/(1 + e) Vn, scaled [m/s]
  double mu_dot = 0;               // alpha S_dot/R [rad/s]
  double phase_rad = 0;            // phi* (6.58), decelerating branch (0, pi/2)
  double impact_acceleration = 0;  // S_ddot* = -R A omega^2 sin(phi*)/alpha [m/s^2, scaled]
};

// The physical minimum of (6.58): the amplitude where its arccos argument is 1,
// (1 - e)/(1 + e) 2 alpha/pi [rad]; independent of omega and g.
double wiper_minimum_amplitude_rad(const PlantConstants& constants);

// (4.21): gamma_dyn = -e^2/(1 + e)^2 g, the impact acceleration that cancels
// the dynamics from a varying e to the post-impact velocity.
double wiper_gamma_dyn(const PlantConstants& constants);

// The amplitude whose steady impact acceleration S_ddot* is gamma_dyn: with
// A cos(phi*) fixed by (6.58), A sin(phi*) = |gamma_dyn| alpha/(R* omega^2).
double wiper_gamma_dyn_amplitude_rad(const PlantConstants& constants);

// The orbit at amplitude A; ParameterError ("amplitude_deg", with the minimum)
// when A is below the physical minimum of (6.58).
WiperPeriodOne wiper_period_one(const PlantConstants& constants, double omega_radps,
                                double amplitude_rad);

// One arm's sinusoid, intrinsic: A f (sin(omega (t - anchor) + phi*) - sin(phi*)).
// At t = anchor it is 0, with rate A f omega cos(phi*) (into the wedge) and
// acceleration -A f omega^2 sin(phi*) (decelerating). f = 1 is the open-loop
// law (6.62) (right arm anchored at phi*/omega, left at (phi* - pi)/omega); the
// feedback (7.8) re-anchors it at t_u[k+1] with f from (7.5)-(7.7).
struct WiperSinusoid {
  double anchor_s = 0;
  double factor = 1;
  ArmSetpoint at(double t_s, const WiperPeriodOne& orbit) const;
};

// The open-loop law (6.62) for `arm` (0 right, 1 left): anti-phase in
// intrinsic coordinates, so each arm is hit at mu = 0 once per period.
WiperSinusoid wiper_open_loop_sinusoid(int arm, const WiperPeriodOne& orbit);

}  // namespace wiper::controllers
