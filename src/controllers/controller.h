#pragma once
// The controller interface: a plugin that drives the arms from what the robot
// senses, and nothing else.
//
//   reset(constants, t0)   once before a run: the validated parameters were
//                          given at construction; `constants` are the model
//                          constants a real controller would know (estimated
//                          e, g, theta, arm geometry, its control period)
//   on_impact(event)       each MEASURED impact (time, arm), delivered at the
//                          first control tick after the sensor reports it; it
//                          may be late, spurious, or missing
//   on_tick(arms) -> cmd   each control tick: the arms' measured position and
//                          rate in, a setpoint per arm out (position, with rate
//                          and acceleration as feed-forward)
//
// A controller must never return a non-finite number and must keep its
// positions inside [arm_min, arm_max] of the constants (clamp_to_range helps).
// docs/controllers.md has a worked example.

#include "core/control_types.h"

namespace wiper::controllers {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void reset(const PlantConstants& constants, double t0_s) = 0;
  virtual void on_impact(const ImpactEvent& event) = 0;
  virtual ArmCommand on_tick(const ArmMeasurement& arms) = 0;
};

// Clamps each arm's position to the constants' range; at a bound the rate and
// acceleration that would push beyond it are zeroed. NaNs become the range's
// midpoint at rest, so that a broken computation can never reach a motor.
ArmCommand clamp_to_range(const ArmCommand& command, const PlantConstants& constants);

}  // namespace wiper::controllers
