#include "analytic/model_parameters.h"

#include <string>

#include "core/enum_names.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

bool is_ball(ModelKind kind) { return kind == ModelKind::kBall || kind == ModelKind::kBallMap; }

const char* to_string(ModelKind kind) {
  return enum_name<ModelKind::kPlanar>(kind, {"rotational", "linear", "ball", "ball-map", "planar"});
}

ModelKind model_kind_named(const std::string& name) {
  for (ModelKind kind : {ModelKind::kRotational, ModelKind::kLinear, ModelKind::kBall,
                         ModelKind::kBallMap, ModelKind::kPlanar})
    if (name == to_string(kind)) return kind;
  throw ParameterError("model", name, "rotational, linear, ball, ball-map or planar");
}

double ModelParameters::gravity() const {
  if (g_mps2) {
    require_positive("g", *g_mps2, "m/s^2");
    return *g_mps2;
  }
  if (is_ball(kind)) return kStandardGravity_mps2;
  require_in_range("incline_deg", incline_deg, 0.0, 90.0, Bound::kOpen, Bound::kClosed, "deg");
  return table_gravity(deg_to_rad(incline_deg));
}

BallModel ModelParameters::ball_model() const {
  BallModel model;
  model.g_mps2 = gravity();
  model.restitution = restitution;
  model.validate();
  return model;
}

BallDynamics ModelParameters::ball_dynamics() const {
  return kind == ModelKind::kBall ? BallDynamics::kExact : BallDynamics::kSmallAmplitudeMap;
}

WedgeModel ModelParameters::wedge_model() const {
  WedgeModel model;
  model.theta_rad = deg_to_rad(theta_deg);
  model.restitution = restitution;
  model.g_mps2 = gravity();
  model.validate();
  return model;
}

PlanarModel ModelParameters::planar_model() const {
  PlanarModel model;
  model.geometry.theta_rad = deg_to_rad(theta_deg);
  model.geometry.pivot_separation_m = pivot_separation_m;
  model.geometry.puck_radius_m = puck_radius_m;
  model.geometry.edge_length_m = arm_length_m;
  model.restitution = restitution;
  model.g_mps2 = gravity();
  model.validate();
  return model;
}

OrbitLabel ModelParameters::label() const {
  OrbitLabel orbit_label{n, m};
  orbit_label.validate();
  return orbit_label;
}

double ModelParameters::amplitude() const {
  if (kind == ModelKind::kRotational || kind == ModelKind::kPlanar) {
    if (amplitude_m) throw ParameterError("amplitude_m", format_number(*amplitude_m) + " m",
                                          "only for linear edges and the ball",
                                          "the rotational models take --amplitude-deg");
    if (!amplitude_deg) throw ParameterError("amplitude_deg", "missing", "a value > 0 deg");
    require_positive("amplitude_deg", *amplitude_deg, "deg");
    return deg_to_rad(*amplitude_deg);
  }
  if (amplitude_deg) throw ParameterError("amplitude_deg", format_number(*amplitude_deg) + " deg",
                                          "only for the rotational models",
                                          std::string("the ") + to_string(kind) +
                                              " model takes --amplitude-m");
  if (!amplitude_m) throw ParameterError("amplitude_m", "missing", "a value > 0 m");
  require_positive("amplitude_m", *amplitude_m, "m");
  return *amplitude_m;
}

}  // namespace wiper::analytic
