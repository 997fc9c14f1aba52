#pragma once
// The full-mode arm's computed-torque servo (ServoKind::kTorque, no Bullet
// types): the torque a motor applies over the next step so that the arm
// follows its command's quadratic.
//
//   tau = I_p (a_c + 2 K (w_c - w) + K^2 (mu_c - mu)) + tau_gravity(mu),
//
// clamped to +-torque_limit, with I_p the arm's inertia about its pivot, K the
// servo's bandwidth (servo_gain_per_s: a critically damped error), and the
// feed-forward of the commanded acceleration a_c and of in-plane gravity on
// the arm's centre. w_c is the commanded rate half a step back (the mean rate
// over the last step), which is what symplectic Euler's velocity represents:
// a quadratic command is then followed exactly.

#include "core/control_types.h"
#include "physics/physics_model.h"

namespace wiper::physics {

// Intrinsic torque [N m] (positive closing the wedge) for arm `arm` at the
// measured (mu, mu_dot), to follow `setpoint` = the command's (position,
// rate, acceleration) at the step's start.
double servo_torque_Nm(const PhysicsModel& model, int arm, const ArmSample& measured,
                       const ArmSetpoint& setpoint);

// The torque that holds the arm against in-plane gravity at mu (intrinsic).
double gravity_hold_torque_Nm(const PhysicsModel& model, int arm, double mu_rad);

}  // namespace wiper::physics
