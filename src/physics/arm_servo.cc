#include "physics/arm_servo.h"

#include <algorithm>

#include "physics/arm_geometry.h"

namespace wiper::physics {

double gravity_hold_torque_Nm(const PhysicsModel& model, int arm, double mu_rad) {
  const ArmPose pose = arm_pose(model, arm, mu_rad, 0.0);
  // The box's centre, as BulletWorld::place_arm puts it.
  const Eigen::Vector2d lever =
      pose.direction * (model.arm.length_m / 2) - pose.normal * (model.arm.width_m / 2);
  // Gravity -m g y at the centre turns the arm by -m g lever.x counter-clockwise;
  // the motor supplies the opposite, converted to intrinsic.
  return sign_of(arm) * model.arm.mass_kg * model.plane_gravity_mps2() * lever.x();
}

double servo_torque_Nm(const PhysicsModel& model, int arm, const ArmSample& measured,
                       const ArmSetpoint& setpoint) {
  const double k = model.motor.servo_gain_per_s, dt = model.step_s;
  const double limit = model.motor.speed_limit_radps;
  const double rate = std::clamp(setpoint.velocity - setpoint.acceleration * dt / 2, -limit, limit);
  const double acceleration = setpoint.acceleration + 2 * k * (rate - measured.velocity) +
                              k * k * (setpoint.position - measured.position);
  const double torque = model.arm_pivot_inertia_kgm2() * acceleration +
                        gravity_hold_torque_Nm(model, arm, measured.position);
  return std::clamp(torque, -model.motor.torque_limit_Nm, model.motor.torque_limit_Nm);
}

}  // namespace wiper::physics
