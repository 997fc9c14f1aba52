#pragma once
// The command in force over one control tick: each arm's quadratic from the
// tick's start (core/control_types.h), evaluated at any instant of the tick.
// Shared by every Bullet world that drives arms, edges or paddles.

#include "core/control_types.h"

namespace wiper::physics {

struct CommandSegment {
  double t0_s = 0;
  ArmCommand command;
  double position(int arm, double t_s) const;
  double velocity(int arm, double t_s) const;
  double acceleration(int arm) const;
};

}  // namespace wiper::physics
