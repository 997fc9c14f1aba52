#include "analysis/figures/figure_7_1.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "analytic/plants.h"
#include "analytic/wedge_orbits.h"
#include "controllers/registry.h"
#include "controllers/wiper_blind_controller.h"
#include "controllers/wiper_period_one.h"
#include "core/parameter_error.h"
#include "sensors/impact_sensor.h"

namespace wiper::figures {

namespace {

// Passes everything through and keeps each tick's command, so that the arm's
// acceleration at a true impact can be read back (the ideal arms follow it).
class CommandLog final : public controllers::Controller {
 public:
  explicit CommandLog(controllers::Controller& inner) : inner_(inner) {}
  void reset(const PlantConstants& constants, double t0_s) override {
    t0_s_ = t0_s;
    tick_s_ = constants.tick_s;
    commands_.clear();
    inner_.reset(constants, t0_s);
  }
  void on_impact(const ImpactEvent& event) override { inner_.on_impact(event); }
  ArmCommand on_tick(const ArmMeasurement& arms) override {
    commands_.push_back(inner_.on_tick(arms));
    return commands_.back();
  }
  // The command in force at t: issued at the last tick strictly before t.
  const ArmCommand* at(double t_s) const {
    if (commands_.empty()) return nullptr;
    const double ticks = std::ceil((t_s - t0_s_) / tick_s_) - 1.0;
    const auto i = static_cast<size_t>(std::clamp(ticks, 0.0, static_cast<double>(commands_.size() - 1)));
    return &commands_[i];
  }

 private:
  controllers::Controller& inner_;
  double t0_s_ = 0, tick_s_ = 1e-3;
  std::vector<ArmCommand> commands_;
};

controllers::ControllerSpec feedback_spec(const Figure71Options& o) {
  controllers::ControllerSpec spec;
  spec.name = "wiper_feedback";
  spec.parameters = {
      {"amplitude_deg", o.gamma_dyn_amplitude ? "gamma_dyn" : format_number(o.amplitude_deg)},
      {"omega_radps", format_number(o.omega_radps)},
      {"kappa_fb", format_number(o.kappa_fb)},
      {"open_loop_impacts", std::to_string(o.open_loop_impacts)},
      {"sync_tolerance_s", format_number(o.sync_tolerance_s)},
      {"pattern_feedforward", o.pattern_feedforward ? "1" : "0"},
  };
  spec.reference = controllers::ReferenceSchedule::figure_7_1(kPi / o.omega_radps);
  return spec;
}

void add_segments(const controllers::ReferenceSchedule& schedule, Figure71Result& result) {
  const auto& segments = schedule.segments();
  const int last_k = static_cast<int>(result.points.size());
  for (size_t i = 0; i < segments.size(); ++i) {
    Figure71Segment segment;
    segment.first_impact = std::max(2, segments[i].from_impact);
    segment.last_impact = i + 1 < segments.size() ? segments[i + 1].from_impact - 1 : last_k;
    segment.last_impact = std::min(segment.last_impact, last_k);
    segment.pattern_s = segments[i].flight_times_s;
    const int count = segment.last_impact - segment.first_impact + 1;
    double sum = 0, sum2 = 0, steady2 = 0;
    const bool followed = i + 1 < segments.size() && segment.last_impact + 1 >= segments[i + 1].from_impact;
    for (int k = segment.first_impact + count / 2; k <= segment.last_impact; ++k) {
      const Figure71Point& p = result.points[static_cast<size_t>(k - 1)];
      const double error = p.flight_s - p.reference_s;
      sum += error;
      sum2 += error * error;
      ++segment.samples;
      if (!(followed && k == segment.last_impact)) steady2 += error * error;
    }
    if (segment.samples > 0) {
      segment.mean_error_s = sum / segment.samples;
      segment.rms_error_s = std::sqrt(sum2 / segment.samples);
      segment.steady_rms_error_s = std::sqrt(steady2 / std::max(1, segment.samples - (followed ? 1 : 0)));
    }
    result.segments.push_back(segment);
  }
}

// S_ddot = R mu_ddot/alpha at the true impacts of the closed-loop period-one
// stretch's last half, and the largest |mu| at closed-loop impacts.
void add_impact_kinematics(const closed_loop::ClosedLoopResult& run, const CommandLog& log,
                           const Figure71Options& o, Figure71Result& result) {
  const double theta = deg_to_rad(o.theta_deg), alpha = std::tan(theta);
  const int first = std::max(o.open_loop_impacts + 2, 26), last = 49;
  double sum = 0;
  int count = 0;
  for (size_t i = 0; i < run.true_impacts.size(); ++i) {
    const int k = static_cast<int>(i) + 1;
    const TrueImpact& impact = run.true_impacts[i];
    if (k > o.open_loop_impacts + 1)
      result.max_abs_impact_angle_rad =
          std::max(result.max_abs_impact_angle_rad, std::abs(impact.arm_position));
    const ArmCommand* command = log.at(impact.t_s);
    if (k < first || k > last || command == nullptr) continue;
    const double R = impact.contact_position / std::cos(theta);
    sum += R * command->arms[impact.arm].acceleration / alpha;
    ++count;
  }
  result.impact_acceleration_mps2 = count > 0 ? sum / count : NAN;
}

// What the controller knows: the plant's nominal constants with the estimated e.
PlantConstants controller_constants(const Figure71Options& o) {
  PlantConstants constants;
  constants.kind = PlantKind::kWiper;
  constants.g_mps2 = o.g_mps2;
  constants.restitution = o.restitution;
  constants.theta_rad = deg_to_rad(o.theta_deg);
  constants.tick_s = o.tick_s;
  return constants;
}

// The puck on the period-one orbit of the open-loop sinusoid (6.62), as the
// controller's model computes it, just after a right impact.
analytic::WiperMapPlantConfig plant_config(const Figure71Options& o, const PlantConstants& constants,
                                           double amplitude) {
  analytic::WedgeModel estimated;
  estimated.theta_rad = constants.theta_rad;
  estimated.restitution = constants.restitution;
  estimated.g_mps2 = constants.g_mps2;
  const analytic::SinusoidalOrbit orbit = analytic::sinusoidal_orbit(
      estimated, analytic::Actuation::kRotational, {1, 1}, amplitude, o.omega_radps);
  analytic::WiperMapPlantConfig config;
  config.model = estimated;
  if (o.plant_restitution >= 0.0 && o.plant_restitution <= 1.0)
    config.model.restitution = o.plant_restitution;
  config.arm_min_rad = constants.arm_min[0];
  config.arm_max_rad = constants.arm_max[0];
  config.arm_length_m = constants.arm_length_m;
  config.start = analytic::orbit_state_right(orbit);
  config.start.Vn *= o.start_Vn_scale;
  return config;
}

void add_points(const closed_loop::ClosedLoopResult& run, const controllers::ReferenceSchedule& reference,
                int impacts, Figure71Result& result) {
  for (size_t i = 0; i < run.measured_impacts.size() && static_cast<int>(i) < impacts; ++i) {
    const int k = static_cast<int>(i) + 1;
    const ImpactEvent& event = run.measured_impacts[i];
    const double flight = i == 0 ? NAN : event.t_s - run.measured_impacts[i - 1].t_s;
    result.points.push_back({k, event.arm, event.t_s, flight, reference.flight_time_s(k)});
  }
}

}  // namespace

Figure71Result run_figure_7_1(const Figure71Options& o) {
  const PlantConstants constants = controller_constants(o);
  Figure71Result result;
  const double amplitude = o.gamma_dyn_amplitude ? controllers::wiper_gamma_dyn_amplitude_rad(constants)
                                                 : deg_to_rad(o.amplitude_deg);
  result.amplitude_deg = rad_to_deg(amplitude);
  result.gamma_dyn_mps2 = controllers::wiper_gamma_dyn(constants);
  result.predicted_acceleration_mps2 =
      controllers::wiper_period_one(constants, o.omega_radps, amplitude).impact_acceleration;
  analytic::WiperMapPlant plant(plant_config(o, constants, amplitude));

  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  const controllers::ControllerSpec spec = feedback_spec(o);
  const std::unique_ptr<controllers::Controller> controller = registry.create(spec, PlantKind::kWiper);
  CommandLog log(*controller);
  sensors::ImpactSensor sensor(sensors::ImpactSensorModel{}, 2);
  closed_loop::ClosedLoopOptions options;
  options.tick_s = o.tick_s;
  options.duration_s = 10.0 * o.impacts * kPi / o.omega_radps;
  options.max_impacts = o.impacts + 1;  // the last one is measured at the tick after it
  const closed_loop::ClosedLoopResult run = closed_loop::run_closed_loop(plant, log, sensor, constants, options);
  result.outcome = run.outcome;
  result.reason = run.reason;
  if (const auto* wiper = dynamic_cast<const controllers::WiperBlindController*>(controller.get()))
    result.controller_fallbacks = wiper->fallbacks();
  add_points(run, spec.reference, o.impacts, result);
  add_segments(spec.reference, result);
  add_impact_kinematics(run, log, o, result);
  return result;
}

Figure71Comparison run_figure_7_1_both(const Figure71Options& options) {
  Figure71Options quoted = options, matched = options;
  quoted.gamma_dyn_amplitude = false;
  matched.gamma_dyn_amplitude = true;
  return {run_figure_7_1(quoted), run_figure_7_1(matched)};
}

}  // namespace wiper::figures
