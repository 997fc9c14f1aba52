#pragma once
// The parameters of one analytic model as a user gives them (the options of
// `wiper analytic` and the keywords of the Python module): degrees at this
// boundary, radians inside, and the orbit to analyse. Both front ends validate
// through these functions, so that the same bad value gets the same message.

#include <optional>
#include <string>

#include "analytic/ball_model.h"
#include "analytic/ball_orbits.h"
#include "analytic/planar_model.h"
#include "analytic/planar_orbit.h"
#include "analytic/wedge_model.h"
#include "analytic/wedge_orbits.h"

namespace wiper::analytic {

enum class ModelKind {
  kRotational,  // Wiper: the rotational map B~ (6.60)
  kLinear,      // parallel edges: the map B (6.3)
  kBall,        // the exact 1D bouncing ball (3.4)-(3.6)
  kBallMap,     // the small-amplitude ball map (Holmes)
  kPlanar,      // Wiper: the exact planar hybrid model (disc puck, pivots apart, 5.2)
};
bool is_ball(ModelKind kind);
const char* to_string(ModelKind kind);
// The kind named `name` (as to_string prints it); ParameterError otherwise.
ModelKind model_kind_named(const std::string& name);

struct ModelParameters {
  ModelKind kind = ModelKind::kRotational;
  double theta_deg = 40.0;
  double restitution = 0.7;
  double incline_deg = 15.0;
  std::optional<double> g_mps2;  // default: 9.81 sin(incline) for wedges, 9.81 for the ball
  int n = 1, m = 1;
  std::optional<double> amplitude_deg;  // rotational
  std::optional<double> amplitude_m;    // linear edges and the ball's paddle
  double omega_radps = 1.1 * 3.14159265358979323846;
  std::optional<double> rho;
  // The exact planar model's geometry (planar).
  double pivot_separation_m = 0.0;
  double puck_radius_m = 0.0;
  double arm_length_m = 1.2;
  // How the exact return map's Jacobian is computed (planar fixed points).
  PlanarJacobian jacobian = PlanarJacobian::kSaltation;

  double gravity() const;
  BallModel ball_model() const;  // validated
  // The ball's dynamics: the exact model (ball) or the small-amplitude map (ball-map).
  BallDynamics ball_dynamics() const;
  WedgeModel wedge_model() const;    // validated
  PlanarModel planar_model() const;  // validated; the geometry options above
  OrbitLabel label() const;
  // The amplitude in the model's unit (rad or m); throws ParameterError if the
  // model's amplitude option is missing or the other one was given.
  double amplitude() const;
};

}  // namespace wiper::analytic
