#pragma once
// The vocabulary a controller shares with a plant: what the robot measures and
// what it commands. Nothing here describes the juggled object: a controller
// sees impact times, which arm was hit, and its own arms' motion, as the real
// Wiper does (accelerometers on the arms, encoders on the motors).
//
// Arm coordinates are intrinsic: an arm's position is its displacement from its
// nominal pose, positive INTO the workspace. For Wiper's arms that is the
// rotation [rad] that closes the wedge (counter-clockwise for the right arm,
// clockwise for the left); for the square wedge's sliding edges and the ball's
// paddle it is the translation [m] along the normal toward the object. Arm 0 is
// the right arm (or the paddle), arm 1 the left arm (core/edge.h).

#include <array>
#include <string>

namespace wiper {

inline constexpr int kMaxArms = 2;

// The plants a controller can be asked to drive.
enum class PlantKind {
  kBall,         // 1D ball on a vibrating paddle (Chapters 3-4)
  kSquareWedge,  // theta = 45 deg, edges sliding along their normals (Fig. 5.4, Section 7.2)
  kWiper,        // edges rotating about their pivots (Chapters 6-7)
};
const char* to_string(PlantKind kind);

// What a real controller may know about its robot: nominal geometry and the
// ESTIMATED model constants (the plant's true e may differ, Section 4.3).
struct PlantConstants {
  PlantKind kind = PlantKind::kWiper;
  int arm_count = 2;
  double g_mps2 = 2.5390;        // gravity in the plane of motion (table-plane for the wedges)
  double restitution = 0.7;      // estimated e
  double theta_rad = 0.6981317007977318;  // nominal edge angle with the vertical (wedges)
  double pivot_separation_m = 0.0;
  double arm_length_m = 1.2;
  // The range an arm may be commanded to; controllers clamp to it.
  std::array<double, kMaxArms> arm_min{-0.6, -0.6};
  std::array<double, kMaxArms> arm_max{0.6, 0.6};
  double tick_s = 1e-3;  // control period
};

// One measured impact: when the sensor says it happened, and on which arm.
struct ImpactEvent {
  double t_s = 0;
  int arm = 0;
};

struct ArmSample {
  double position = 0;  // rad or m, intrinsic
  double velocity = 0;  // per second
};

// The arms' own sensors at a control tick.
struct ArmMeasurement {
  double t_s = 0;
  int arm_count = 2;
  std::array<ArmSample, kMaxArms> arms{};
};

// A setpoint for one arm: where it should be now, with its rate and
// acceleration as feed-forward. An ideal arm follows the quadratic
// position + velocity tau + acceleration tau^2 / 2 until the next tick.
struct ArmSetpoint {
  double position = 0;
  double velocity = 0;
  double acceleration = 0;
};

struct ArmCommand {
  std::array<ArmSetpoint, kMaxArms> arms{};
};

// True when every number of the command is finite.
bool is_finite(const ArmCommand& command, int arm_count);

}  // namespace wiper
