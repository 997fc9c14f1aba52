#include "cli/model_options.h"

#include <map>
#include <string>

namespace wiper::cli {

void add_model_options(CLI::App& command, ModelOptions& options) {
  const std::map<std::string, ModelKind> kinds{{"rotational", ModelKind::kRotational},
                                               {"linear", ModelKind::kLinear},
                                               {"ball", ModelKind::kBall},
                                               {"ball-map", ModelKind::kBallMap},
                                               {"planar", ModelKind::kPlanar}};
  command.add_option("--model", options.kind,
                     "rotational (Wiper, map B~ 6.60), linear (parallel edges, map B 6.3), "
                     "ball (exact 1D ball 3.4-3.6), ball-map (small-amplitude ball map), "
                     "planar (exact planar Wiper, 5.1-5.2; fixed-point and iterate)")
      ->transform(CLI::CheckedTransformer(kinds, CLI::ignore_case))
      ->capture_default_str();
  command.add_option("--theta-deg", options.theta_deg, "edge angle with the vertical [deg], (0, 90)")
      ->capture_default_str();
  command.add_option("--e", options.restitution, "coefficient of restitution, [0, 1]")
      ->capture_default_str();
  command.add_option("--incline-deg", options.incline_deg,
                     "table tilt [deg]: g = 9.81 sin(incline) for the wedges")
      ->capture_default_str();
  command.add_option("--g", options.g_mps2,
                     "effective gravity [m/s^2], overrides --incline-deg (ball default 9.81)");
  command.add_option("--n", options.n, "periods between impacts on one edge (6.37); ball: period-n")
      ->capture_default_str();
  command.add_option("--m", options.m, "right-to-left flight of (2m-1) rho half-periods (6.44)")
      ->capture_default_str();
  command.add_option("--amplitude-deg", options.amplitude_deg,
                     "edge rotation amplitude A [deg] (rotational model)");
  command.add_option("--amplitude-m", options.amplitude_m,
                     "edge or paddle amplitude [m] (linear model, ball)");
  command.add_option("--omega", options.omega_radps, "vibration frequency omega [rad/s]")
      ->capture_default_str();
  command.add_option("--pivot-separation-m", options.pivot_separation_m,
                     "planar: distance between the arms' pivots [m]")
      ->capture_default_str();
  command.add_option("--puck-radius-m", options.puck_radius_m, "planar: puck radius [m]")
      ->capture_default_str();
  command.add_option("--arm-length-m", options.arm_length_m, "planar: arm length [m]")
      ->capture_default_str();
  command.add_option("--rho", options.rho,
                     "energy split rho of a period-two orbit (6.44); default: from (6.52)");
  command
      .add_option("--jacobian", options.jacobian,
                  "planar: the return map's Jacobian in closed form through the impacts "
                  "(saltation) or by central differences (differences)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, analytic::PlanarJacobian>{
              {"saltation", analytic::PlanarJacobian::kSaltation},
              {"differences", analytic::PlanarJacobian::kDifferences}},
          CLI::ignore_case))
      ->default_str("saltation");
}

}  // namespace wiper::cli
