#pragma once
// A scenario: everything one run needs, typed and validated, as the loader
// (loader.h) produces it from a YAML file (docs/scenarios.md). Inside, every
// quantity is SI and every angle in radians; degrees exist only in the file.
// The model (constant parameters: plant, motors, sensor, controller) is kept
// apart from the state the run starts from (initial). A Scenario is a value:
// the loader returns it whole and nothing changes it afterwards.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analytic/ball_model.h"
#include "analytic/planar_model.h"
#include "analytic/wedge_model.h"
#include "controllers/plugin_launch.h"
#include "controllers/registry.h"
#include "core/control_types.h"
#include "sensors/accelerometer_sensor.h"
#include "sensors/impact_sensor.h"

namespace wiper::scenario {

// How the plant is simulated.
enum class Backend {
  kPhysics,      // rigid-body physics of the robot (Bullet, docs/physics.md)
  kExactPlanar,  // Wiper's exact planar hybrid model (5.1)-(5.2)
  kExact,        // the exact event-driven ball (3.4)-(3.6); for the square wedge, one per edge
  kMap,          // the small-amplitude maps: B~ (6.60) for Wiper, B (6.3), the ball map
};
const char* to_string(Backend backend);

// The plant's TRUE constants.
struct PlantSpec {
  PlantKind kind = PlantKind::kWiper;
  Backend backend = Backend::kMap;
  double theta_rad = 0;           // edge angle with the vertical; pi/4 for the square wedge; 0 for the ball
  double incline_rad = 0;         // table tilt (wedges); 0 for the ball
  double gravity_mps2 = 9.81;     // gravity itself
  double g_mps2 = 0;              // in the plane of motion: gravity sin(incline) (wedges), gravity (ball)
  double restitution = 0.7;       // Newton's e
  double friction = 0;            // Coulomb coefficient puck-arm (physics only)
  double pivot_separation_m = 0;  // Wiper: d between the pivots
  double arm_length_m = 0;        // Wiper: L from the pivot
  double puck_radius_m = 0;       // wedges: 0 is the thesis's point puck
  double puck_mass_kg = 0;        // wedges (physics)
  double puck_thickness_m = 0.01; // wedges (physics)
  double arm_mass_kg = 1.0;       // each arm (physics)
  bool ideal_physics = false;     // physics: arms of infinite mass on their commands, no friction
  double arm_min = 0, arm_max = 0;  // the arms' range: rad (Wiper) or m (square wedge, ball)
  bool operator==(const PlantSpec&) const = default;
};

// The arms' motors (Wiper; read by the physics backend only, as
// physics/physics_model.h's MotorSpec).
struct MotorSpec {
  double servo_gain_per_s = 0;    // Kp of the velocity servo
  double torque_limit_nm = 0;     // peak torque
  double speed_limit_radps = 0;   // commanded rates are clamped to it
  double rotor_inertia_kgm2 = 0;  // reflected rotor inertia, added to the arm's
  bool operator==(const MotorSpec&) const = default;
};

// How impacts are detected (sensors/sensor.h). Each model's seed is the
// sensor's seed (by default the scenario's).
enum class SensorKind {
  kContact,        // the plant's impact events, made late, missed or spurious (impact_sensor.h)
  kAccelerometer,  // the arms' own motion, as the lab's accelerometers (accelerometer_sensor.h)
};
const char* to_string(SensorKind kind);

struct SensorSpec {
  SensorKind kind = SensorKind::kContact;
  sensors::ImpactSensorModel contact;               // kind contact
  sensors::AccelerometerSensorModel accelerometer;  // kind accelerometer
  std::uint64_t seed() const { return kind == SensorKind::kContact ? contact.seed : accelerometer.seed; }
  bool operator==(const SensorSpec&) const = default;
};

struct ControllerSetup {
  std::string name;         // a registered controller...
  std::string plugin_path;  // ...or an external plugin, made absolute at load
  std::string python_path;  // ...or a Python controller's file, made absolute at load
  std::string python_class; // the class in it, when the file holds several ("": the only one)
  // Every parameter as text (registry's convention); for a built-in, the
  // declared defaults of the parameters the file did not give are filled in.
  std::map<std::string, std::string> parameters;
  double tick_s = 1e-3;                 // control period
  // A plugin only: where it runs (controllers/plugin_launch.h) and, in its own
  // process, how long the plugin host waits for each call (a Python
  // controller always runs in its own process). A built-in keeps these
  // defaults, which mean nothing for it.
  controllers::PluginIsolation isolation = controllers::PluginIsolation::kProcess;
  double call_timeout_s = controllers::PluginHostOptions{}.call_timeout_s;
  // The constants the controller is told (it may believe wrong values).
  double restitution_estimate = 0.7;
  double g_estimate_mps2 = 0;
  double theta_estimate_rad = 0;        // wedges
  bool operator==(const ControllerSetup&) const = default;
};

enum class InitialKind { kThrow, kOrbit };

struct InitialCondition {
  InitialKind kind = InitialKind::kThrow;
  // kThrow: the object's free start. Ball: {height} and {velocity} along the
  // paddle's axis; wedges: {x, y} in the table plane (planar_model.h's frame).
  std::vector<double> position_m, velocity_mps;
  double time_s = 0;  // the instant of the throw (the controllers' clocks start at 0)
  // kOrbit: the (n, m) orbit's fixed point (wedge_orbits.h, ball_orbits.h),
  // each state variable scaled by 1 + perturbation.
  int n = 1, m = 1;
  double perturbation = 0;
  bool operator==(const InitialCondition&) const = default;
};

struct StopCondition {  // whichever comes first
  std::optional<double> duration_s;
  std::optional<long long> impacts;
  bool operator==(const StopCondition&) const = default;
};

enum class OutputItem { kImpacts, kDetections, kTrajectory, kSummary, kFigures, kVideo };
const char* to_string(OutputItem item);

struct OutputSpec {
  std::string directory;          // relative to the working directory of the run
  std::vector<OutputItem> write;  // in the order given, each once
  double frame_rate_hz = 30;      // arms samples and video frames
  bool operator==(const OutputSpec&) const = default;
};

struct Scenario {
  std::string name, description;
  PlantSpec plant;
  MotorSpec motors;
  SensorSpec sensor;
  ControllerSetup controller;
  controllers::ReferenceSchedule reference;  // empty unless the controller tracks one
  InitialCondition initial;
  StopCondition stop;
  std::uint64_t seed = 1;
  OutputSpec output;
};
bool operator==(const Scenario& a, const Scenario& b);

// The plant's true models, for the analytic backends.
analytic::WedgeModel wedge_model(const PlantSpec& plant);
analytic::PlanarModel planar_model(const PlantSpec& plant);
analytic::BallModel ball_model(const PlantSpec& plant);
// What the controller is told at reset: nominal geometry, ESTIMATED constants.
PlantConstants controller_constants(const Scenario& scenario);
// The registry's view of the controller (name or plugin, parameters, reference).
controllers::ControllerSpec controller_spec(const Scenario& scenario);

}  // namespace wiper::scenario
