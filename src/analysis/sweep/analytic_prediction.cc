#include "analysis/sweep/analytic_prediction.h"

#include <cmath>
#include <stdexcept>

#include "analytic/stability_region.h"
#include "core/units.h"

namespace wiper::sweep {

namespace {
const std::string kTheta = "plant.theta_deg";
const std::string kRestitution = "plant.restitution";
const std::string kAmplitude = "controller.parameters.amplitude_deg";
// The frequency only scales time (Section 6.5): any value gives the same verdict.
constexpr double kOmega = 1.1 * kPi;
}  // namespace

AnalyticPrediction predict(const MapSpec& map, const OrbitPoint& p) {
  AnalyticPrediction prediction;
  if (map.analytic == AnalyticRegion::kNone) return prediction;
  analytic::WedgeModel model;
  model.theta_rad = p.theta_rad;
  model.restitution = p.restitution;
  model.g_mps2 = p.g_mps2;
  const auto spectrum = analytic::orbit_spectrum_at(model, analytic::Actuation::kRotational, {map.n, map.m},
                                                    p.amplitude_rad, kOmega);
  if (!spectrum) return prediction;
  prediction.exists = true;
  prediction.spectral_radius = spectrum->spectral_radius;
  prediction.stable = spectrum->spectral_radius < 1.0;
  return prediction;
}

std::optional<OrbitPoint> orbit_point(const scenario::Scenario& s) {
  if (s.plant.kind != PlantKind::kWiper || s.controller.name != "sinusoidal") return std::nullopt;
  const auto amplitude = s.controller.parameters.find("amplitude_deg");
  if (amplitude == s.controller.parameters.end()) return std::nullopt;
  return OrbitPoint{s.plant.theta_rad, s.plant.restitution, s.plant.g_mps2, deg_to_rad(std::stod(amplitude->second))};
}

bool is_orbit_axis(const std::string& key) { return key == kTheta || key == kRestitution || key == kAmplitude; }

void set_axis_value(OrbitPoint& p, const std::string& key, double value) {
  if (key == kTheta) p.theta_rad = deg_to_rad(value);
  else if (key == kRestitution) p.restitution = value;
  else if (key == kAmplitude) p.amplitude_rad = deg_to_rad(value);
  else throw std::logic_error("not an orbit axis: " + key);
}

}  // namespace wiper::sweep
