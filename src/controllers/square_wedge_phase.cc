// square_wedge_phase: blind phase control of the square wedge (Section 7.2).
//
// With edges sliding along their normals at theta = 45 deg the puck's motion
// decouples into two 1D bouncing balls, one along each edge's normal, each under
// g / sqrt(2) (Section 5.2). Each edge runs the integral deadbeat controller of
// its own axis ((4.14), (4.5)-(4.7), (4.25)-(4.26); deadbeat.cc), and the two
// axes' reference impact times keep the phase shift Phi* of (7.1):
//   t_rho[k_x] = t_a + sum of the reference flights up to k_x        (right edge, arm 0)
//   t_rho[k_y] = t_rho[k_x = k_y] + Phi* / (2 pi) T                 (left edge, arm 1)
// (for a constant flight T = 2 pi / omega this is (7.1) with t_a the anchor). Phi* = pi
// gives the period-one orbit of the wedge; any other Phi* a period-two orbit.
//
//   inputs      measured impact times (ImpactEvent: arm 0 = right edge = x axis,
//               arm 1 = left edge = y axis) and the edges' measured positions
//               and rates (ArmMeasurement)
//   outputs     each edge's setpoint (position along its normal [m], rate,
//               acceleration), clamped to the edges' range
//   constants   estimated e and table-plane g of PlantConstants
//   reference   position_ref: each edge's position at impact [m];
//               flight_times_s: the flight between two impacts on one edge
//               (per axis), e.g. {2 pi / omega}; the clock is anchored at the
//               first measured impact of either edge
//   parameters  phase_shift_rad [rad]: Phi* of (7.1), default pi
//               gamma_mps2 [m/s^2]: (4.7)'s acceleration, or gamma_stat /
//                 gamma_dyn resolved with the axis gravity g / sqrt(2)
//               noise_level, noise_seed: (4.24) on each edge's observer
//               window [-]: acceptance window, fraction of the predicted flight
//
// Fallback and faults per edge as for deadbeat (deadbeat.cc): the open-loop
// sinusoid of the axis before two consistent impacts on that edge and after a
// fault; never NaN; clamped to the edges' range.
#include "controllers/ball_controller.h"
#include "controllers/builtins.h"
#include "core/units.h"

namespace wiper::controllers {

void register_square_wedge_phase(ControllerRegistry& registry) {
  ControllerInfo info;
  info.name = "square_wedge_phase";
  info.summary = "blind integral deadbeat control of each edge of the square wedge with the "
                 "phase shift Phi* between the axes (Section 7.2, (7.1), (4.25))";
  info.plants = {PlantKind::kSquareWedge};
  info.parameters = {{"phase_shift_rad", "rad", kPi, 0.0, 2.0 * kPi,
                      "Phi* of (7.1): the left edge's reference impacts lag the right's by "
                      "Phi* / (2 pi) of a flight; pi gives the period-one orbit"},
                     gamma_parameter(), noise_level_parameter(), noise_seed_parameter(),
                     window_parameter()};
  info.needs_reference = true;
  info.needs_flight_times = true;
  info.create = [](const ParameterValues& values, const ReferenceSchedule& reference) {
    const BallAxisSettings settings =
        ball_settings("square_wedge_phase", values, BallLaw::kDeadbeatIntegral, true);
    return std::make_unique<SquareWedgePhase>(settings, reference,
                                              values.number("phase_shift_rad"));
  };
  registry.add(std::move(info));
}

}  // namespace wiper::controllers
