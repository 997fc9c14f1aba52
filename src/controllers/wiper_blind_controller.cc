#include "controllers/wiper_blind_controller.h"

#include <cmath>

#include "core/enum_names.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::controllers {

namespace {

int integer_parameter(const std::string& controller, const std::string& name, double value) {
  if (value != std::round(value))
    throw ParameterError(controller + "." + name, format_number(value), "an integer");
  return static_cast<int>(value);
}

}  // namespace

std::vector<ParameterSpec> wiper_common_parameter_specs() {
  const WiperCommonParameters d;
  return {
      {"amplitude_deg", "deg", d.amplitude_deg, 0.1, 30.0,
       "A of the sinusoids (6.62) and (7.8); gamma_dyn: the amplitude whose impact "
       "acceleration R* mu_ddot*/alpha is gamma_dyn (4.21)",
       {"gamma_dyn"}},
      {"omega_radps", "rad/s", d.omega_radps, 0.5, 20.0,
       "omega of the sinusoids; the period-one flight is pi/omega"},
      {"open_loop_impacts", "", static_cast<double>(d.open_loop_impacts), 5.0, 1e6,
       "impacts in open loop (6.62) before the loop closes (integer; the observer's "
       "start-up fit needs the first 5)"},
      {"sync_tolerance_s", "s", d.sync_tolerance_s, 1e-3, 0.2,
       "half-width of the window around each predicted impact (7.4): detections "
       "outside it are rejected; it must exceed the model's prediction error (on the map, "
       "about 0.1 s when the estimated e is 0.02 off)"},
      {"max_coasted", "", static_cast<double>(d.max_coasted), 0.0, 10.0,
       "missed detections in a row bridged by the observer before it starts up again "
       "(integer)"},
  };
}

WiperCommonParameters wiper_common_parameters(const std::string& controller,
                                              const ParameterValues& values) {
  WiperCommonParameters p;
  p.gamma_dyn_amplitude = values.symbol("amplitude_deg") == "gamma_dyn";
  p.amplitude_deg = values.number("amplitude_deg");
  p.omega_radps = values.number("omega_radps");
  p.open_loop_impacts =
      integer_parameter(controller, "open_loop_impacts", values.number("open_loop_impacts"));
  p.sync_tolerance_s = values.number("sync_tolerance_s");
  p.max_coasted = integer_parameter(controller, "max_coasted", values.number("max_coasted"));
  return p;
}

ControllerInfo wiper_blind_controller_info(const std::string& name, const std::string& summary,
                                           std::vector<ParameterSpec> own_parameters) {
  for (ParameterSpec& spec : wiper_common_parameter_specs()) own_parameters.push_back(std::move(spec));
  ControllerInfo info;
  info.name = name;
  info.summary = summary;
  info.plants = {PlantKind::kWiper};
  info.parameters = std::move(own_parameters);
  info.needs_reference = true;
  info.needs_flight_times = true;
  return info;
}

void require_nominal_impact_position(const std::string& controller,
                                     const ReferenceSchedule& reference) {
  for (size_t i = 0; i < reference.segments().size(); ++i)
    if (reference.segments()[i].position_ref != 0.0)
      throw ParameterError("reference[" + std::to_string(i) + "].position_ref",
                           format_number(reference.segments()[i].position_ref), "0",
                           controller + " aims at impacts on the nominal angle (mu_rho* = 0, (7.4))");
}

const char* to_string(WiperMode mode) {
  return enum_name<WiperMode::kFallback>(mode, {"open-loop", "closed-loop", "fallback"});
}

void WiperBlindController::reset(const PlantConstants& constants, double /*t0_s*/) {
  if (constants.kind != PlantKind::kWiper || constants.arm_count != 2)
    throw ParameterError("plant", to_string(constants.kind), "wiper",
                         "the Wiper controllers drive two rotating arms");
  constants_ = constants;
  const double amplitude = common_.gamma_dyn_amplitude ? wiper_gamma_dyn_amplitude_rad(constants)
                                                       : deg_to_rad(common_.amplitude_deg);
  orbit_ = wiper_period_one(constants, common_.omega_radps, amplitude);
  WiperSyncOptions options;
  options.tolerance_s = common_.sync_tolerance_s;
  options.max_coasted = common_.max_coasted;
  options.min_flight_s = 0.2 * orbit_.flight_s;
  options.max_flight_s = 4.0 * orbit_.flight_s;
  sync_.emplace(constants, options);
  for (int arm = 0; arm < kMaxArms; ++arm) sinusoid_[arm] = wiper_open_loop_sinusoid(arm, orbit_);
  mode_ = WiperMode::kOpenLoop;
  fallbacks_ = 0;
}

void WiperBlindController::on_impact(const ImpactEvent& event) {
  // Handled at the next tick, once the arms' motion after the impact is measured.
  if (sync_) sync_->queue(event);
}

ArmSetpoint WiperBlindController::closed_loop_setpoint(int arm, double t_s) const {
  return sinusoid_[arm].at(t_s, orbit_);
}

ArmCommand WiperBlindController::on_tick(const ArmMeasurement& arms) {
  ArmCommand command;
  if (!sync_) return clamp_to_range(command, constants_);  // not reset: rest at the nominal angle
  decided_.clear();
  sync_->tick(arms, decided_);
  for (const WiperImpact& impact : decided_) handle(impact);
  if (mode_ == WiperMode::kClosedLoop && !sync_->synced()) fall_back();
  for (int arm = 0; arm < kMaxArms; ++arm)
    command.arms[arm] = mode_ == WiperMode::kClosedLoop ? closed_loop_setpoint(arm, arms.t_s)
                                                        : sinusoid_[arm].at(arms.t_s, orbit_);
  command = clamp_to_range(command, constants_);
  sync_->record_command(command);
  return command;
}

void WiperBlindController::handle(const WiperImpact& impact) {
  // The arm just hit changes its law only on evidence that it was hit: a
  // confirmed detection or a start-up fit. A bridged impact may be a late one:
  // that arm keeps approaching until the other arm's impact.
  const bool final = impact.kind == WiperImpactKind::kConfirmed || impact.kind == WiperImpactKind::kStarted;
  bool closing = false;
  if (mode_ != WiperMode::kClosedLoop) {
    const bool ready = mode_ == WiperMode::kFallback || impact.index >= common_.open_loop_impacts;
    if (!ready || !sync_->synced() || impact.kind == WiperImpactKind::kConfirmed) return;
    mode_ = WiperMode::kClosedLoop;
    closing = true;
  }
  bool ok = impact.kind == WiperImpactKind::kConfirmed || plan_next(impact, closing);
  if (ok && final) ok = plan_hit(impact);
  if (!ok) fall_back();
}

void WiperBlindController::fall_back() {
  ++fallbacks_;
  mode_ = WiperMode::kFallback;
  // (6.62) again, phase-continuous with the last prediction when there is one:
  // the arm to be hit next at its predicted time, the other half a period away.
  const WiperImpact& latest = sync_->latest();
  const double predicted = latest.estimate.t_s + latest.next.time_s;
  if (latest.next.ok && std::isfinite(predicted)) {
    const int arm = 1 - latest.estimate.arm;
    sinusoid_[arm] = {predicted, 1.0};
    sinusoid_[1 - arm] = {predicted + orbit_.flight_s, 1.0};
  } else {
    for (WiperSinusoid& sinusoid : sinusoid_) sinusoid.factor = 1.0;
  }
  sync_->lose_sync();
}

}  // namespace wiper::controllers
