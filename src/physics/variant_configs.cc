// The variants' configs: validation (impossible physics refused before
// anything runs) and the analytic point model's equivalent start.

#include <cmath>

#include "core/parameter_error.h"
#include "physics/internal/spec_checks.h"
#include "physics/variant_plants.h"

namespace wiper::physics {

namespace {
const double kCos45 = std::sqrt(0.5);
// A start touching a plate is allowed to within rounding (a puck placed on the
// face by computing the face's position).
constexpr double kTouchTolerance_m = 1e-9;

void validate_plate(const std::string& name, const PlateSpec& plate) {
  require_positive(name + ".length", plate.length_m, "m");
  require_non_negative(name + ".overlap", plate.overlap_m, "m");
  require_positive(name + ".width", plate.width_m, "m");
  require_positive(name + ".height", plate.height_m, "m");
  require_positive(name + ".mass", plate.mass_kg, "kg");
}

// A full-mode motor must at least hold its plate against gravity along the axis.
void validate_motor(const LinearMotorSpec& motor, double step_s, double weight_N, PhysicsMode mode) {
  require_positive("motor.servo_gain", motor.servo_gain_per_s, "1/s");
  require_in_range("motor.servo_gain * step", motor.servo_gain_per_s * step_s, 0.0, 0.5, Bound::kOpen,
                   Bound::kOpen);
  require_positive("motor.speed_limit", motor.speed_limit_mps, "m/s");
  require_positive("motor.force_limit", motor.force_limit_N, "N");
  if (mode == PhysicsMode::kFull && !(motor.force_limit_N > weight_N))
    throw ParameterError("motor.force_limit", format_number(motor.force_limit_N) + " N",
                         "more than the plate's weight along its axis, " + format_number(weight_N) + " N",
                         "the motor could not hold its plate");
}

void validate_range(const char* name, double lo, double hi, const ArmSample& start, const std::string& start_name) {
  require_finite(std::string(name) + "_min", lo, "m");
  require_in_range(std::string(name) + "_max", hi, lo, INFINITY, Bound::kOpen, Bound::kOpen, "m");
  require_in_range(start_name + ".position", start.position, lo, hi, Bound::kClosed, Bound::kClosed, "m");
  require_finite(start_name + ".velocity", start.velocity, "m/s");
}
}  // namespace

double SquareWedgePhysicsConfig::plane_gravity_mps2() const {
  return table.g_mps2 * std::sin(table.incline_rad);
}

void SquareWedgePhysicsConfig::validate() const {
  validate_step(step_s);
  validate_table(table);
  validate_puck(puck);
  validate_plate("edge", edge);
  validate_motor(motor, step_s, edge.mass_kg * plane_gravity_mps2() * kCos45, mode);
  validate_contact(contact);
  validate_range("edge", edge_min_m, edge_max_m, edges[0], "edges.right");
  validate_range("edge", edge_min_m, edge_max_m, edges[1], "edges.left");
  require_positive("escape_distance", escape_distance_m, "m");
  require_finite("puck.spin", puck_spin_radps, "rad/s");
  for (int axis = 0; axis < 2; ++axis) {
    require_finite("puck.velocity", puck_velocity_mps[axis], "m/s");
    require_finite("puck.position", puck_position_m[axis], "m");
  }
  // The puck starts inside the wedge: its surface on the inner side of both faces.
  const std::array<PointStart, 2> point = point_model_start(*this);
  for (int i = 0; i < 2; ++i)
    if (point[static_cast<std::size_t>(i)].height_m < edges[static_cast<std::size_t>(i)].position - kTouchTolerance_m)
      throw ParameterError("puck.position", format_number(puck_position_m.x()) + ", " + format_number(puck_position_m.y()) + " m",
                           "a centre at least the puck's radius inside both edges",
                           std::string("the puck would start through the ") + (i == 0 ? "right" : "left") + " edge");
  require_in_range("puck.position (distance from the vertex)", puck_position_m.norm(), 0.0, escape_distance_m,
                   Bound::kClosed, Bound::kOpen, "m");
}

void BallPhysicsConfig::validate() const {
  validate_step(step_s);
  require_positive("g", g_mps2, "m/s^2");
  require_positive("ball.mass", ball.mass_kg, "kg");
  require_positive("ball.radius", ball.radius_m, "m");
  validate_plate("paddle", paddle);
  validate_motor(motor, step_s, paddle.mass_kg * g_mps2, mode);
  require_in_range("restitution", restitution, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  validate_range("paddle", paddle_min_m, paddle_max_m, paddle_start, "paddle_start");
  require_positive("escape_height", escape_height_m, "m");
  require_finite("ball_velocity", ball_velocity_mps, "m/s");
  require_in_range("ball_height", ball_height_m, paddle_start.position + ball.radius_m - kTouchTolerance_m,
                   paddle_start.position + escape_height_m, Bound::kClosed, Bound::kOpen, "m");
}

std::array<PointStart, 2> point_model_start(const SquareWedgePhysicsConfig& config) {
  // Heights along n_r = (-c, c) and n_l = (c, c).
  const Eigen::Vector2d n_right(-kCos45, kCos45), n_left(kCos45, kCos45);
  const double r = config.puck.radius_m;
  return {PointStart{config.puck_position_m.dot(n_right) - r, config.puck_velocity_mps.dot(n_right)},
          PointStart{config.puck_position_m.dot(n_left) - r, config.puck_velocity_mps.dot(n_left)}};
}

PointStart point_model_start(const BallPhysicsConfig& config) {
  return {config.ball_height_m - config.ball.radius_m, config.ball_velocity_mps};
}

}  // namespace wiper::physics
