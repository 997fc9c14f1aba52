#include "physics/physics_model.h"

#include <cmath>

#include "core/parameter_error.h"
#include "core/units.h"
#include "physics/internal/spec_checks.h"

namespace wiper::physics {

void require_non_negative(const std::string& name, double value, const char* unit) {
  require_in_range(name, value, 0.0, INFINITY, Bound::kClosed, Bound::kOpen, unit);
}

void require_finite(const std::string& name, double value, const char* unit) {
  require_in_range(name, value, -INFINITY, INFINITY, Bound::kOpen, Bound::kOpen, unit);
}

void validate_step(double step_s) { require_in_range("step", step_s, 0.0, 0.01, Bound::kOpen, Bound::kClosed, "s"); }

void validate_table(const TableSpec& table) {
  require_in_range("table.incline", rad_to_deg(table.incline_rad), 0.0, 90.0, Bound::kClosed, Bound::kOpen, "deg");
  require_non_negative("table.g", table.g_mps2, "m/s^2");
  require_non_negative("table.drag", table.drag_per_s, "1/s");
}

void validate_puck(const PuckSpec& puck) {
  require_positive("puck.mass", puck.mass_kg, "kg");
  require_positive("puck.radius", puck.radius_m, "m");
  require_positive("puck.thickness", puck.thickness_m, "m");
  require_non_negative("puck.inertia", puck.inertia_kgm2, "kg m^2");
}

void validate_contact(const ContactSpec& contact) {
  require_in_range("contact.restitution", contact.restitution, 0.0, 1.0, Bound::kClosed, Bound::kClosed);
  require_non_negative("contact.friction", contact.friction, "");
}


double PuckSpec::effective_inertia_kgm2() const {
  return inertia_kgm2 > 0 ? inertia_kgm2 : 0.5 * mass_kg * radius_m * radius_m;
}

double ArmSpec::effective_inertia_kgm2() const {
  return inertia_kgm2 > 0 ? inertia_kgm2
                          : mass_kg * (length_m * length_m + width_m * width_m) / 12.0;
}

double PhysicsModel::plane_gravity_mps2() const { return table.g_mps2 * std::sin(table.incline_rad); }

double PhysicsModel::arm_pivot_inertia_kgm2() const {
  // The hinge sits on the inner face's end: L/2 along and w/2 across from the centre.
  const double offset2 = (arm.length_m * arm.length_m + arm.width_m * arm.width_m) / 4;
  return arm.effective_inertia_kgm2() + arm.mass_kg * offset2 + motor.rotor_inertia_kgm2;
}

void PhysicsModel::validate() const {
  require_in_range("theta", rad_to_deg(theta_rad), 0.0, 90.0, Bound::kOpen, Bound::kOpen, "deg");
  validate_step(step_s);
  validate_table(table);
  require_non_negative("pivot_separation", pivot_separation_m, "m");
  validate_puck(puck);
  require_positive("arm.length", arm.length_m, "m");
  require_positive("arm.width", arm.width_m, "m");
  require_positive("arm.height", arm.height_m, "m");
  require_positive("arm.mass", arm.mass_kg, "kg");
  require_non_negative("arm.inertia", arm.inertia_kgm2, "kg m^2");
  require_positive("motor.servo_gain", motor.servo_gain_per_s, "1/s");
  require_in_range("motor.servo_gain * step", motor.servo_gain_per_s * step_s, 0.0, 0.5,
                   Bound::kOpen, Bound::kOpen);
  require_positive("motor.torque_limit", motor.torque_limit_Nm, "N m");
  require_positive("motor.speed_limit", motor.speed_limit_radps, "rad/s");
  require_non_negative("motor.rotor_inertia", motor.rotor_inertia_kgm2, "kg m^2");
  validate_contact(contact);
}

}  // namespace wiper::physics
