#pragma once
// What the blind Wiper controllers (wiper_feedback, wiper_mirror) share: the
// observer (7.3) kept in step by the synchroniser, the open-loop sinusoid
// (6.62) for the start-up and the fallback, and the switch to closed loop.
//
//   inputs      measured impacts (time, arm); the arms' measured mu, mu_dot
//   outputs     both arms' setpoints (intrinsic angle [rad], rate [rad/s],
//               acceleration [rad/s^2]), clamped to the arms' range
//   parameters  amplitude_deg [deg] (or gamma_dyn), omega_radps [rad/s],
//               open_loop_impacts, sync_tolerance_s [s], max_coasted
//
// Modes:
//   open loop   from reset: (6.62), right arm A (sin(omega t) - sin(phi*)),
//               left A (sin(omega t + pi) - sin(phi*)), with the observer
//               starting up (wiper_synchroniser.h)
//   closed loop once the observer is synchronised and open_loop_impacts
//               impacts have been counted: the derived law, re-planned at
//               each accepted, bridged or revised impact (the arm just hit
//               only once the impact is final)
//   fallback    when the synchronisation is lost (missed detections in a row,
//               an unphysical estimate) or the law cannot be planned: (6.62)
//               again, anchored on the last predicted impact, until the
//               start-up fit succeeds again; then closed loop at once
// No command is ever non-finite: clamp_to_range() replaces a NaN by the
// range's midpoint, and every plan is checked before it is used.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/parameters.h"
#include "controllers/reference.h"
#include "controllers/registry.h"
#include "controllers/wiper_period_one.h"
#include "controllers/wiper_synchroniser.h"

namespace wiper::controllers {

struct WiperCommonParameters {
  double amplitude_deg = 9.0;
  bool gamma_dyn_amplitude = false;  // amplitude_deg = gamma_dyn
  double omega_radps = 3.4557519189487724;  // 1.1 pi
  int open_loop_impacts = 10;
  double sync_tolerance_s = 0.04;
  int max_coasted = 4;
};

// The declarations of the common parameters, and their validated values
// (ParameterError for a non-integer count).
std::vector<ParameterSpec> wiper_common_parameter_specs();
WiperCommonParameters wiper_common_parameters(const std::string& controller,
                                              const ParameterValues& values);
// A blind Wiper law's registry entry without its create(): the name, summary,
// its own parameters followed by the common ones, the Wiper plant, and the
// reference of flight times that every blind law tracks.
ControllerInfo wiper_blind_controller_info(const std::string& name, const std::string& summary,
                                           std::vector<ParameterSpec> own_parameters);
// The Wiper laws aim at impacts on the nominal angle (mu_rho* = 0 of (7.4)).
void require_nominal_impact_position(const std::string& controller,
                                     const ReferenceSchedule& reference);

enum class WiperMode { kOpenLoop, kClosedLoop, kFallback };
const char* to_string(WiperMode mode);

class WiperBlindController : public Controller {
 public:
  // ParameterError when the constants are not Wiper's or the amplitude is
  // below the minimum of (6.58) for the estimated e and theta.
  void reset(const PlantConstants& constants, double t0_s) final;
  void on_impact(const ImpactEvent& event) final;
  ArmCommand on_tick(const ArmMeasurement& arms) final;

  WiperMode mode() const { return mode_; }
  int fallbacks() const { return fallbacks_; }
  const WiperSyncStats& sync_stats() const { return sync_->stats(); }
  const WiperPeriodOne& orbit() const { return orbit_; }  // after reset

 protected:
  explicit WiperBlindController(const WiperCommonParameters& common) : common_(common) {}
  // Closed loop, after impact k on arm a: plan_next() sets the law of the
  // other arm (to be hit at k+1), at once and again on each revision;
  // `closing` on the first impact of a closed-loop stretch. plan_hit() sets
  // arm a's law once the detection is confirmed (its window closed) or at a
  // start-up; never for a bridged impact. Until then arm a keeps the law it
  // was to be hit with, so that a spurious early detection or a late impact
  // finds it still approaching. False: the law cannot be planned (fall back).
  virtual bool plan_next(const WiperImpact& impact, bool closing) = 0;
  virtual bool plan_hit(const WiperImpact& impact) = 0;
  virtual ArmSetpoint closed_loop_setpoint(int arm, double t_s) const;
  const PlantConstants& constants() const { return constants_; }
  const WiperObserver& observer() const { return sync_->observer(); }

  WiperSinusoid sinusoid_[kMaxArms];  // (6.62) in open loop; (7.8) uses them too

 private:
  WiperCommonParameters common_;
  PlantConstants constants_;
  WiperPeriodOne orbit_;
  std::optional<WiperSynchroniser> sync_;
  std::vector<WiperImpact> decided_;
  WiperMode mode_ = WiperMode::kOpenLoop;
  int fallbacks_ = 0;

  void handle(const WiperImpact& impact);
  void fall_back();
};

}  // namespace wiper::controllers
