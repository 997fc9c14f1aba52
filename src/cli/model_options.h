#pragma once
// Command-line options shared by the analytic subcommands: the physical model
// (degrees at this boundary, radians inside) and the orbit to analyse.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "analytic/planar_model.h"
#include "analytic/planar_orbit.h"
#include "analytic/wedge_model.h"
#include "analytic/wedge_orbits.h"

namespace wiper::cli {

enum class ModelKind {
  kRotational,  // Wiper: the rotational map B~ (6.60)
  kLinear,      // parallel edges: the map B (6.3)
  kBall,        // the exact 1D bouncing ball (3.4)-(3.6)
  kBallMap,     // the small-amplitude ball map (Holmes)
  kPlanar,      // Wiper: the exact planar hybrid model (disc puck, pivots apart, 5.2)
};
bool is_ball(ModelKind kind);
const char* to_string(ModelKind kind);

struct ModelOptions {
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
  // The exact planar model's geometry (--model planar).
  double pivot_separation_m = 0.0;
  double puck_radius_m = 0.0;
  double arm_length_m = 1.2;
  // How the exact return map's Jacobian is computed (fixed-point --model planar).
  analytic::PlanarJacobian jacobian = analytic::PlanarJacobian::kSaltation;

  double gravity() const;
  analytic::WedgeModel wedge_model() const;  // validated
  analytic::PlanarModel planar_model() const;  // validated; the geometry options above
  analytic::OrbitLabel label() const;
  // The amplitude in the model's unit (rad or m); throws ParameterError if the
  // model's amplitude option is missing or the other one was given.
  double amplitude() const;
};

void add_model_options(CLI::App& command, ModelOptions& options);

}  // namespace wiper::cli
