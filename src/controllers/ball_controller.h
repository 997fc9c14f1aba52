#pragma once
// The blind controllers of Chapter 4 behind the Controller interface, and the
// parameter declarations they share (deadbeat.cc, blind_mirror.cc,
// square_wedge_phase.cc register them).
//
//   BallController       one BallAxis (ball_axis.h) on the paddle, arm 0
//   SquareWedgePhase     two BallAxis, one per edge of the square wedge, each
//                        under g / sqrt(2) (Section 5.2), in the integral form
//                        with reference impact times shifted by Phi* (7.1)
//
// Both see only measured impact times and their arms' measurements.

#include <vector>

#include "controllers/ball_axis.h"
#include "controllers/controller.h"
#include "controllers/parameters.h"

namespace wiper::controllers {

class BallController final : public Controller {
 public:
  BallController(BallAxisSettings settings, ReferenceSchedule schedule);
  BallController(const BallController&) = delete;
  BallController& operator=(const BallController&) = delete;
  void reset(const PlantConstants& constants, double t0_s) override;
  void on_impact(const ImpactEvent& event) override;
  ArmCommand on_tick(const ArmMeasurement& arms) override;
  const BallAxisStatus& status() const { return axis_.status(); }

 private:
  PlantConstants constants_;
  ReferenceClock clock_;  // before axis_, which points to it
  BallAxis axis_;
};

class SquareWedgePhase final : public Controller {
 public:
  // phase_shift_rad: Phi* of (7.1); the left edge's (arm 1) reference impacts
  // lag the right edge's (arm 0) by Phi* / (2 pi) of a flight.
  SquareWedgePhase(BallAxisSettings settings, ReferenceSchedule schedule, double phase_shift_rad);
  SquareWedgePhase(const SquareWedgePhase&) = delete;
  SquareWedgePhase& operator=(const SquareWedgePhase&) = delete;
  void reset(const PlantConstants& constants, double t0_s) override;
  void on_impact(const ImpactEvent& event) override;
  ArmCommand on_tick(const ArmMeasurement& arms) override;
  const BallAxisStatus& status(int arm) const { return axes_[arm == 0 ? 0 : 1].status(); }

 private:
  PlantConstants constants_;
  ReferenceClock clock_;
  BallAxis axes_[2];
};

// Shared declarations (name, unit, default, range, symbols).
ParameterSpec gamma_parameter();        // gamma_mps2, or gamma_stat / gamma_dyn
ParameterSpec noise_level_parameter();  // noise_level: eps_nl of (4.24)
ParameterSpec noise_seed_parameter();   // noise_seed
ParameterSpec window_parameter();       // window: acceptance window, fraction of a flight

// Reads the shared parameters into settings; refuses a non-integer seed
// (ParameterError naming "<controller>.noise_seed").
BallAxisSettings ball_settings(const std::string& controller, const ParameterValues& values,
                               BallLaw law, bool has_gamma);

// Refuses a reference whose post-impact velocity is not positive: the laws
// need v_rho > 0 (a ball that leaves the paddle).
void require_positive_velocity(const ReferenceSchedule& schedule);

}  // namespace wiper::controllers
