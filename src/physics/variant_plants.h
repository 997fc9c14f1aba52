#pragma once
// The physics variants of the thesis's machine, behind the Plant interface
// (plant/plant.h), built from plain config structs:
//
//   square wedge   theta = 45 deg, the two edges plates that TRANSLATE along
//                  their inward normals (Fig. 5.4, Sections 5.2 and 7.2); the
//                  puck glides on the inclined table between them. Arm 0 is the
//                  right edge, n_r = (-cos 45, sin 45); arm 1 the left,
//                  n_l = (cos 45, sin 45); an edge at intrinsic position a is
//                  the line through a n (docs/recording.md), so both at 0 meet
//                  at the origin (the vertex).
//   ball           the 1D ball on a vibrating paddle (Chapters 3-4): a sphere on
//                  the vertical axis above a paddle whose top face is at the
//                  intrinsic position s (arm 0).
//
// Both run in Bullet (double precision) in two modes (physics/physics_model.h):
// kFull, finite-mass plates driven by force-limited velocity servos; kIdeal,
// plates that follow the command exactly (infinite mass) and Newton's law at
// the exact instant, which agrees with the analytic plants (analytic/plants.h)
// once the object's radius is taken out (point_model_start below).
//
//   inputs   ArmCommand per tick (plate positions [m], held as quadratics)
//   outputs  ArmMeasurement, TrueImpact per impact, kLost with a reason when
//            the object leaves (over a tip, past an edge's end, through a
//            plate, farther than the escape distance)

#include <Eigen/Core>
#include <array>
#include <memory>

#include "core/control_types.h"
#include "plant/plant.h"
#include "physics/physics_model.h"
#include "physics/variant_specs.h"

namespace wiper::physics {

struct SquareWedgePhysicsConfig {
  physics::PhysicsMode mode = physics::PhysicsMode::kFull;
  physics::ImpactTiming timing = physics::ImpactTiming::kCorrected;
  double step_s = 1e-3;             // the physics step and the control tick
  physics::TableSpec table;         // incline (15 deg), g, drag
  physics::PuckSpec puck;           // mass, radius, thickness, inertia
  PlateSpec edge;                   // both edges alike
  LinearMotorSpec motor;
  physics::ContactSpec contact;     // restitution, friction (full mode)
  double t0_s = 0;
  // The puck's free start: its centre in the table frame (x horizontal, y up
  // the table, the vertex at the origin), its velocity and spin.
  Eigen::Vector2d puck_position_m{0.0, 0.3};
  Eigen::Vector2d puck_velocity_mps{0.0, 0.0};
  double puck_spin_radps = 0;
  std::array<ArmSample, 2> edges{};  // the edges' start (position [m], rate [m/s])
  double edge_min_m = -0.5, edge_max_m = 0.5;  // the range reported to controllers
  double escape_distance_m = 10.0;   // a puck farther than this from the origin is lost

  double plane_gravity_mps2() const;  // g sin(incline)
  // Refuses impossible physics (ParameterError): the physics library's ranges
  // for the table, puck, contact and step, non-positive plate sizes or masses,
  // a motor too weak to hold its plate, a puck that starts through an edge.
  void validate() const;
};

struct BallSpec {
  double mass_kg = 0.05;
  double radius_m = 0.02;
};

struct BallPhysicsConfig {
  physics::PhysicsMode mode = physics::PhysicsMode::kFull;
  physics::ImpactTiming timing = physics::ImpactTiming::kCorrected;
  double step_s = 1e-3;
  double g_mps2 = 9.81;              // along the paddle's axis
  BallSpec ball;
  PlateSpec paddle{0.30, 0.0, 0.02, 0.30, 1.0};  // a 30 cm square, 2 cm thick, 1 kg
  LinearMotorSpec motor;
  double restitution = 0.7;          // Newton's e (normal impacts: no friction)
  double t0_s = 0;
  // The ball's free start: its centre's height and velocity.
  double ball_height_m = 0.3, ball_velocity_mps = 0.0;
  ArmSample paddle_start{};          // the paddle's start (position [m], rate [m/s])
  double paddle_min_m = -0.5, paddle_max_m = 0.5;  // the range reported to controllers
  double escape_height_m = 10.0;     // a ball this far above the paddle is lost

  void validate() const;  // as SquareWedgePhysicsConfig::validate
};

// The start of the analytic point model (analytic/plants.h) that the ideal
// mode reproduces: the object's surface point that meets each plate, i.e. its
// centre's height along each normal minus its radius.
struct PointStart {
  double height_m = 0;
  double velocity_mps = 0;
};
std::array<PointStart, 2> point_model_start(const SquareWedgePhysicsConfig& config);  // right, left
PointStart point_model_start(const BallPhysicsConfig& config);

// Validate the config (ParameterError) and build the plant in its initial state.
std::unique_ptr<Plant> make_square_wedge_physics_plant(const SquareWedgePhysicsConfig& config);
std::unique_ptr<Plant> make_ball_physics_plant(const BallPhysicsConfig& config);

}  // namespace wiper::physics
