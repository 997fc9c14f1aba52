#pragma once
// INTERNAL to src/physics: the range checks every Bullet world's model shares
// (ParameterError naming the key), written once for PhysicsModel::validate
// and the variants' configs (variant_configs.cc).

#include <string>

#include "physics/physics_model.h"

namespace wiper::physics {

void require_non_negative(const std::string& name, double value, const char* unit);
void require_finite(const std::string& name, double value, const char* unit);
void validate_step(double step_s);         // (0, 0.01] s
void validate_table(const TableSpec& table);  // incline [0, 90) deg, g >= 0, drag >= 0
void validate_puck(const PuckSpec& puck);
void validate_contact(const ContactSpec& contact);  // e in [0, 1], friction >= 0

}  // namespace wiper::physics
