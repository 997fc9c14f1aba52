#pragma once
// The specs the variants add to the physics library's (physics/physics_model.h):
// a translating plate (a square wedge's sliding edge, the ball's paddle) and
// its linear motor. SI units, the unit in each name.

namespace wiper::physics {

struct PlateSpec {
  double length_m = 0.60;    // the face's extent from the vertex (wedge) or its full length (paddle)
  double overlap_m = 0.10;   // wedge: how far each face reaches beyond the vertex (see docs/physics.md)
  double width_m = 0.02;     // behind the face, along its normal
  double height_m = 0.03;    // along the table normal (wedge) or the paddle's depth (ball)
  double mass_kg = 1.0;      // the moving mass (full mode)
};

// A velocity servo on the plate's axis, as the Wiper arms' (physics/physics_model.h),
// with a force and a speed limit. Full mode only; ideal plates follow the command.
struct LinearMotorSpec {
  double servo_gain_per_s = 200.0;  // Kp; Kp * step must stay below 0.5
  double force_limit_N = 100.0;     // peak force, gravity compensation included
  double speed_limit_mps = 5.0;     // commanded rates are clamped to this
};

}  // namespace wiper::physics
