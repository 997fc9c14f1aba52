#include "analysis/sweep/analytic_prediction.h"

#include <cmath>
#include <stdexcept>

#include "analysis/sweep/cell_derivations.h"
#include "analytic/planar_orbit.h"
#include "analytic/planar_projection.h"
#include "analytic/planar_region.h"
#include "analytic/stability_region.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::sweep {

namespace {
const std::string kTheta = "plant.theta_deg";
const std::string kRestitution = "plant.restitution";
const std::string kAmplitude = "controller.parameters.amplitude_deg";
// The frequency only scales time (Section 6.5): any value gives B~'s verdict.
constexpr double kOmega = 1.1 * kPi;

double wrapped(double angle) {
  const double w = std::fmod(angle, 2.0 * kPi);
  return w < 0 ? w + 2.0 * kPi : w;
}

analytic::WedgeModel wedge_model(const OrbitPoint& p) { return {p.theta_rad, p.restitution, p.g_mps2}; }

AnalyticPrediction predict_map(const MapSpec& map, const OrbitPoint& p) {
  AnalyticPrediction prediction;
  const auto spectrum = analytic::orbit_spectrum_at(wedge_model(p), analytic::Actuation::kRotational,
                                                    {map.n, map.m}, p.amplitude_rad, kOmega);
  if (!spectrum) return prediction;
  prediction.exists = true;
  prediction.spectral_radius = spectrum->spectral_radius;
  prediction.stable = spectrum->spectral_radius < 1.0;
  return prediction;
}

// The exact orbit's steady state: B~'s impact phases moved by the exact
// orbit's impact-time offsets, the exact contact points and flights.
OrbitFigures exact_figures(const analytic::PlanarModel& model, const analytic::SinusoidalOrbit& orbit,
                           const analytic::PlanarFixedPoint& fixed) {
  OrbitFigures figures;
  const analytic::PlanarReturnMap map(model, orbit);
  const auto impacts = analytic::planar_orbit_impacts(map, orbit, fixed.x);
  if (!impacts) return figures;
  const double w = orbit.kinematics.omega_radps;
  const double map_phase[2] = {orbit.phase_right_rad, orbit.phase_left_rad};
  for (int edge = 0; edge < 2; ++edge) {
    figures.position_m[edge] = impacts->contact_m[edge];
    figures.phase_rad[edge] = wrapped(map_phase[edge] + w * (impacts->time_s[edge] - impacts->map_time_s[edge]));
  }
  figures.flight_after_s[0] = impacts->time_s[1] - impacts->time_s[0];
  figures.flight_after_s[1] = impacts->pattern_s - figures.flight_after_s[0];
  return figures;
}

AnalyticPrediction predict_planar(const MapSpec& map, const OrbitPoint& p) {
  AnalyticPrediction prediction;
  if (!std::isfinite(p.omega_radps) || !(p.omega_radps > 0)) return prediction;
  analytic::PlanarModel model;
  model.geometry = {p.theta_rad, p.pivot_separation_m, p.arm_length_m, p.puck_radius_m};
  model.restitution = p.restitution;
  model.g_mps2 = p.g_mps2;
  analytic::SinusoidalOrbit orbit;
  std::optional<analytic::PlanarVerdict> verdict;
  try {
    model.validate();
    orbit = analytic::sinusoidal_orbit(wedge_model(p), analytic::Actuation::kRotational, {map.n, map.m},
                                       p.amplitude_rad, p.omega_radps);
    verdict = analytic::planar_verdict_at(model, {map.n, map.m}, p.amplitude_rad, p.omega_radps,
                                          Eigen::Vector4d::Zero());
  } catch (const ParameterError&) {
    return prediction;  // no B~ orbit to drive the arms, or no such geometry
  }
  if (!verdict) return prediction;
  prediction.exists = true;
  prediction.spectral_radius = verdict->fixed.spectrum.spectral_radius;
  prediction.stable = verdict->stable;
  prediction.orbit = exact_figures(model, orbit, verdict->fixed);
  return prediction;
}

}  // namespace

AnalyticPrediction predict(const MapSpec& map, const OrbitPoint& p) {
  if (map.analytic == AnalyticRegion::kNone) return {};
  return map.model == AnalyticModel::kPlanar ? predict_planar(map, p) : predict_map(map, p);
}

std::optional<OrbitPoint> orbit_point(const scenario::Scenario& s) {
  if (s.plant.kind != PlantKind::kWiper || s.controller.name != "sinusoidal") return std::nullopt;
  const auto amplitude = s.controller.parameters.find("amplitude_deg");
  if (amplitude == s.controller.parameters.end()) return std::nullopt;
  OrbitPoint point{s.plant.theta_rad, s.plant.restitution, s.plant.g_mps2, deg_to_rad(std::stod(amplitude->second))};
  if (const auto omega = s.controller.parameters.find("omega_radps"); omega != s.controller.parameters.end())
    point.omega_radps = std::stod(omega->second);
  point.pivot_separation_m = s.plant.pivot_separation_m;
  point.puck_radius_m = s.plant.puck_radius_m;
  point.arm_length_m = s.plant.arm_length_m;
  return point;
}

OrbitPoint follow_derivations(const Derivations& derive, const MapSpec& map, OrbitPoint p) {
  if (derive.lever_exact_pivots) p.pivot_separation_m = 2.0 * p.puck_radius_m * std::cos(p.theta_rad);
  if (derive.omega_for_impact_distance_m > 0) {
    try {
      p.omega_radps = omega_for_impact_distance(wedge_model(p), {map.n, map.m}, p.amplitude_rad,
                                                derive.omega_for_impact_distance_m);
    } catch (const ParameterError&) {
      // No orbit at this amplitude: nothing to derive, and nothing to predict.
    }
  }
  return p;
}

bool is_orbit_axis(const std::string& key) { return key == kTheta || key == kRestitution || key == kAmplitude; }

void set_axis_value(OrbitPoint& p, const std::string& key, double value) {
  if (key == kTheta) p.theta_rad = deg_to_rad(value);
  else if (key == kRestitution) p.restitution = value;
  else if (key == kAmplitude) p.amplitude_rad = deg_to_rad(value);
  else throw std::logic_error("not an orbit axis: " + key);
}

}  // namespace wiper::sweep
