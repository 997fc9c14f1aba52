// The plant and motors sections, read from their field lists (fields.h).
#include <algorithm>

#include "core/units.h"
#include "scenario/backends.h"
#include "scenario/fields.h"
#include "scenario/sections.h"

namespace wiper::scenario {

namespace {

std::vector<std::string> plant_keys() {
  std::vector<std::string> keys = {"kind", "backend"};
  for (const std::string& key : field_keys(plant_fields())) keys.push_back(key);
  return keys;
}

std::vector<std::string> backends_of(PlantKind kind) {
  std::vector<std::string> names;
  for (const std::string& name : backend_names())
    if (find_backend(kind, backend_from(name))) names.push_back(name);
  return names;
}

// The keys of another plant kind, refused before the backend is read: the
// kind alone decides them.
void refuse_foreign_keys(const MapReader& plant, PlantKind kind, const std::string& kind_name) {
  std::vector<std::string> own = {"kind", "backend"};
  for (const Field<PlantSpec>& field : plant_fields())
    if (field.applies_to_kind(static_cast<unsigned>(kind))) own.push_back(field.key);
  for (const Field<PlantSpec>& field : plant_fields())
    if (!field.applies_to_kind(static_cast<unsigned>(kind)))
      plant.refuse(field.key, "does not apply to the " + kind_name + " plant",
                   "a key of the " + kind_name + " plant: " + join(own));
}

Backend read_backend(const MapReader& plant, PlantKind kind, const std::string& kind_name) {
  const std::string name = plant.choice("backend", backend_names(), std::nullopt);
  const std::vector<std::string> allowed = backends_of(kind);
  if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
    plant.fail("backend", "'" + name + "' does not apply to the " + kind_name + " plant",
               "one of: " + join(allowed));
  return backend_from(name);
}

// The analytic models' own checks, as a second line of defence.
void validate_models(const MapReader& plant, const PlantSpec& spec) {
  try {
    if (spec.kind == PlantKind::kBall) {
      ball_model(spec).validate();
    } else {
      wedge_model(spec).validate();
      if (spec.kind == PlantKind::kWiper) planar_model(spec).validate();
    }
  } catch (const ParameterError& error) {
    throw ScenarioError(plant.where(), "plant", error.what(), "a physically possible plant");
  }
}

}  // namespace

PlantSpec read_plant(const MapReader& root) {
  const MapReader plant(&root.require("plant", "a map with kind and backend (docs/scenarios.md)"),
                        "plant", plant_keys(), root.where());
  const std::string kind_name = plant.choice("kind", plant_kind_names(), std::nullopt);
  PlantSpec spec;
  spec.kind = plant_kind_from(kind_name);
  refuse_foreign_keys(plant, spec.kind, kind_name);
  spec.backend = read_backend(plant, spec.kind, kind_name);
  const bool physics = spec.backend == Backend::kPhysics;
  for (const Field<PlantSpec>& field : plant_fields()) {
    if (!field.applies_to_kind(static_cast<unsigned>(spec.kind))) continue;
    if (field.physics_only && !physics)
      plant.refuse(field.key, "applies only to the physics backend", "backend: physics, or no " + field.key);
    else
      read_field(plant, field, spec, physics);
  }
  if (physics && spec.kind != PlantKind::kBall && spec.puck_radius_m == 0.0)
    plant.fail("puck_radius_m", "a point puck (0 m) in the physics backend",
               "a radius in (0, 0.2] m (only the maps and exact models take a point puck)");
  // What the plane of motion sees.
  if (spec.kind == PlantKind::kBall) {
    spec.g_mps2 = spec.gravity_mps2;
  } else {
    spec.g_mps2 = table_gravity(spec.incline_rad, spec.gravity_mps2);
    if (spec.kind == PlantKind::kSquareWedge) spec.theta_rad = kPi / 4;  // the square wedge is square
  }
  validate_models(plant, spec);
  return spec;
}

MotorSpec read_motors(const MapReader& root, const PlantSpec& plant) {
  if (plant.kind != PlantKind::kWiper)
    root.refuse("motors", std::string("does not apply to the ") + to_string(plant.kind) + " plant",
                "motors only for the wiper plant (its arms' servos)");
  const MapReader motors(root.get("motors"), "motors", field_keys(motor_fields()), root.where());
  MotorSpec spec;
  for (const Field<MotorSpec>& field : motor_fields()) read_field(motors, field, spec, false);
  return spec;
}

const std::vector<std::string>& plant_kind_names() {
  static const std::vector<std::string> names = {"wiper", "square-wedge", "ball"};
  return names;
}

PlantKind plant_kind_from(const std::string& name) {
  if (name == "ball") return PlantKind::kBall;
  if (name == "square-wedge") return PlantKind::kSquareWedge;
  return PlantKind::kWiper;
}

const std::vector<std::string>& backend_names() {
  static const std::vector<std::string> names = {"physics", "exact-planar", "exact", "map"};
  return names;
}

Backend backend_from(const std::string& name) {
  if (name == "physics") return Backend::kPhysics;
  if (name == "exact-planar") return Backend::kExactPlanar;
  if (name == "exact") return Backend::kExact;
  return Backend::kMap;
}

const std::vector<std::string>& output_item_names() {
  static const std::vector<std::string> names = {"impacts", "detections", "trajectory",
                                                 "summary", "figures",    "video"};
  return names;
}

OutputItem output_item_from(const std::string& name) {
  const auto& names = output_item_names();
  return static_cast<OutputItem>(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace wiper::scenario
