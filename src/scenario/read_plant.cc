// The plant, motors and sensor sections. Ranges are physical: e in [0, 1],
// theta in (0, 90) deg, masses and lengths positive; the upper bounds only
// catch typos (a 50 m arm, a 500 g table).
#include <algorithm>
#include <limits>

#include "core/units.h"
#include "scenario/sections.h"

namespace wiper::scenario {

namespace {

constexpr Bound kOpen = Bound::kOpen, kClosed = Bound::kClosed;

const std::vector<std::string> kPlantKeys = {
    "kind",          "backend",      "theta_deg",          "incline_deg",
    "gravity_mps2",  "restitution",  "friction",           "pivot_separation_m",
    "arm_length_m",  "puck_radius_m", "puck_mass_kg",      "arm_min_deg",
    "arm_max_deg",   "arm_min_m",    "arm_max_m",          "physics_mode",
    "arm_mass_kg",   "puck_thickness_m"};

// The keys that mean nothing for a plant kind.
std::vector<std::string> foreign_keys(PlantKind kind) {
  switch (kind) {
    case PlantKind::kWiper: return {"arm_min_m", "arm_max_m"};
    case PlantKind::kSquareWedge:
      return {"theta_deg", "pivot_separation_m", "arm_length_m", "arm_min_deg", "arm_max_deg"};
    case PlantKind::kBall:
      return {"theta_deg", "incline_deg", "friction", "pivot_separation_m", "arm_length_m",
              "puck_radius_m", "puck_mass_kg", "arm_min_deg", "arm_max_deg", "puck_thickness_m"};
  }
  return {};
}

std::vector<std::string> backends_of(PlantKind kind) {
  switch (kind) {
    case PlantKind::kWiper: return {"physics", "exact-planar", "map"};
    case PlantKind::kSquareWedge: return {"physics", "exact", "map"};
    case PlantKind::kBall: return {"physics", "exact", "map"};
  }
  return {};
}

void refuse_foreign_keys(const MapReader& plant, PlantKind kind, const std::string& kind_name) {
  const std::vector<std::string> foreign = foreign_keys(kind);
  std::vector<std::string> own;
  for (const std::string& key : kPlantKeys)
    if (std::find(foreign.begin(), foreign.end(), key) == foreign.end()) own.push_back(key);
  for (const std::string& key : foreign)
    plant.refuse(key, "does not apply to the " + kind_name + " plant",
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

// The rigid-body simulation's own keys: meaningless for the analytic backends.
void read_physics_keys(const MapReader& plant, PlantSpec& spec) {
  if (spec.backend == Backend::kPhysics) {
    spec.ideal_physics = plant.choice("physics_mode", {"full", "ideal"}, std::string("full")) == "ideal";
    spec.arm_mass_kg = plant.number("arm_mass_kg", {0, 100, kOpen, kClosed, "kg"}, 1.0);
  } else {
    for (const char* key : {"physics_mode", "arm_mass_kg"})
      plant.refuse(key, "applies only to the physics backend", "backend: physics, or no " + std::string(key));
  }
}

void read_wedge_keys(const MapReader& plant, PlantSpec& spec) {
  spec.incline_rad = plant.degrees("incline_deg", {0, 90, kOpen, kClosed, "deg"}, kDefaultIncline_deg);
  spec.g_mps2 = table_gravity(spec.incline_rad, spec.gravity_mps2);
  // The defaults of physics/physics_model.h (the thesis's machine) where the
  // physics reads them; the maps' point puck and long arms elsewhere.
  const bool physics = spec.backend == Backend::kPhysics;
  spec.friction = plant.number("friction", {0, 2, kClosed, kClosed, ""}, 0.3);
  spec.puck_radius_m = plant.number("puck_radius_m", {0, 0.2, kClosed, kClosed, "m"}, physics ? 0.03 : 0.0);
  if (physics && spec.puck_radius_m == 0.0)
    plant.fail("puck_radius_m", "a point puck (0 m) in the physics backend",
               "a radius in (0, 0.2] m (only the maps and exact models take a point puck)");
  spec.puck_mass_kg = plant.number("puck_mass_kg", {0, 10, kOpen, kClosed, "kg"}, 0.05);
  read_physics_keys(plant, spec);
  if (physics)
    spec.puck_thickness_m = plant.number("puck_thickness_m", {0, 0.2, kOpen, kClosed, "m"}, 0.01);
  else
    plant.refuse("puck_thickness_m", "applies only to the physics backend", "backend: physics, or no puck_thickness_m");
  if (spec.kind == PlantKind::kWiper) {
    spec.theta_rad = plant.degrees("theta_deg", {0, 90, kOpen, kOpen, "deg"}, 40.0);
    spec.pivot_separation_m = plant.number("pivot_separation_m", {0, 1, kClosed, kClosed, "m"}, 0.10);
    // Long enough for the thesis's orbits: Chapter 6's impacts 0.7 m out,
    // Chapter 7's 0.92-0.97 m (physics/physics_model.h's default too).
    spec.arm_length_m = plant.number("arm_length_m", {0, 5, kOpen, kClosed, "m"}, 1.2);
    spec.arm_min = plant.degrees("arm_min_deg", {-90, 0, kClosed, kOpen, "deg"}, -30.0);
    spec.arm_max = plant.degrees("arm_max_deg", {0, 90, kOpen, kClosed, "deg"}, 30.0);
  } else {
    spec.theta_rad = kPi / 4;  // the square wedge is square
  }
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
                        "plant", kPlantKeys, root.where());
  const std::string kind_name = plant.choice("kind", plant_kind_names(), std::nullopt);
  PlantSpec spec;
  spec.kind = plant_kind_from(kind_name);
  refuse_foreign_keys(plant, spec.kind, kind_name);
  spec.backend = read_backend(plant, spec.kind, kind_name);
  spec.gravity_mps2 = plant.number("gravity_mps2", {0, 100, kOpen, kClosed, "m/s^2"}, kStandardGravity_mps2);
  spec.restitution = plant.number("restitution", {0, 1, kClosed, kClosed, ""}, 0.7);
  if (spec.kind == PlantKind::kBall) {
    spec.g_mps2 = spec.gravity_mps2;
    read_physics_keys(plant, spec);
  } else {
    read_wedge_keys(plant, spec);
  }
  if (spec.kind != PlantKind::kWiper) {
    spec.arm_min = plant.number("arm_min_m", {-10, 0, kClosed, kOpen, "m"}, -0.5);
    spec.arm_max = plant.number("arm_max_m", {0, 10, kOpen, kClosed, "m"}, 0.5);
  }
  validate_models(plant, spec);
  return spec;
}

MotorSpec read_motors(const MapReader& root, const PlantSpec& plant) {
  if (plant.kind != PlantKind::kWiper)
    root.refuse("motors", std::string("does not apply to the ") + to_string(plant.kind) + " plant",
                "motors only for the wiper plant (its arms' servos)");
  const MapReader motors(root.get("motors"), "motors",
                         {"servo_gain_per_s", "torque_limit_nm", "speed_limit_radps",
                          "rotor_inertia_kgm2"},
                         root.where());
  // physics/physics_model.h's MotorSpec and its defaults.
  MotorSpec spec;
  spec.servo_gain_per_s = motors.number("servo_gain_per_s", {0, 1000, kOpen, kClosed, "1/s"}, 200.0);
  spec.torque_limit_nm = motors.number("torque_limit_nm", {0, 1000, kOpen, kClosed, "N m"}, 5.0);
  spec.speed_limit_radps = motors.number("speed_limit_radps", {0, 1000, kOpen, kClosed, "rad/s"}, 20.0);
  spec.rotor_inertia_kgm2 = motors.number("rotor_inertia_kgm2", {0, 10, kClosed, kClosed, "kg m^2"}, 0.0);
  return spec;
}

sensors::ImpactSensorModel read_sensor(const MapReader& root, std::uint64_t seed) {
  const MapReader sensor(root.get("sensor"), "sensor",
                         {"latency_s", "jitter_s", "miss_probability", "false_rate_hz",
                          "late_probability", "late_delay_s"},
                         root.where());
  sensors::ImpactSensorModel model;
  model.latency_s = sensor.number("latency_s", {0, 1, kClosed, kClosed, "s"}, 0.0);
  model.jitter_s = sensor.number("jitter_s", {0, 1, kClosed, kClosed, "s"}, 0.0);
  model.miss_probability = sensor.number("miss_probability", {0, 1, kClosed, kClosed, ""}, 0.0);
  model.false_rate_hz = sensor.number("false_rate_hz", {0, 1000, kClosed, kClosed, "Hz"}, 0.0);
  model.late_probability = sensor.number("late_probability", {0, 1, kClosed, kClosed, ""}, 0.0);
  model.late_delay_s = sensor.number("late_delay_s", {0, 1, kClosed, kClosed, "s"}, 0.05);
  model.seed = seed;
  try {
    model.validate();
  } catch (const ParameterError& error) {
    throw ScenarioError(sensor.where(), "sensor", error.what(), "a valid impact sensor");
  }
  return model;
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
