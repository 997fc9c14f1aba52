#include "scenario/scenario.h"

#include "core/enum_names.h"
#include "core/units.h"

namespace wiper::scenario {

const char* to_string(Backend backend) {
  return enum_name<Backend::kMap>(backend, {"physics", "exact-planar", "exact", "map"});
}

const char* to_string(OutputItem item) {
  return enum_name<OutputItem::kVideo>(item, {"impacts", "detections", "trajectory", "summary", "figures", "video"});
}

const char* to_string(SensorKind kind) {
  return enum_name<SensorKind::kAccelerometer>(kind, {"contact", "accelerometer"});
}

namespace {

bool same(const controllers::ReferenceSchedule& a, const controllers::ReferenceSchedule& b) {
  if (a.segments().size() != b.segments().size()) return false;
  for (std::size_t i = 0; i < a.segments().size(); ++i) {
    const controllers::ReferenceSegment& x = a.segments()[i];
    const controllers::ReferenceSegment& y = b.segments()[i];
    if (x.from_impact != y.from_impact || x.position_ref != y.position_ref ||
        x.velocity_ref != y.velocity_ref || x.flight_times_s != y.flight_times_s)
      return false;
  }
  return true;
}

}  // namespace

bool operator==(const Scenario& a, const Scenario& b) {
  return a.name == b.name && a.description == b.description && a.plant == b.plant &&
         a.motors == b.motors && a.sensor == b.sensor && a.controller == b.controller &&
         same(a.reference, b.reference) && a.initial == b.initial && a.stop == b.stop &&
         a.seed == b.seed && a.output == b.output;
}

analytic::WedgeModel wedge_model(const PlantSpec& plant) {
  analytic::WedgeModel model;
  model.theta_rad = plant.theta_rad;
  model.restitution = plant.restitution;
  model.g_mps2 = plant.g_mps2;
  return model;
}

analytic::PlanarModel planar_model(const PlantSpec& plant) {
  analytic::PlanarModel model;
  model.geometry.theta_rad = plant.theta_rad;
  model.geometry.pivot_separation_m = plant.pivot_separation_m;
  model.geometry.edge_length_m = plant.arm_length_m;
  model.geometry.puck_radius_m = plant.puck_radius_m;
  model.restitution = plant.restitution;
  model.g_mps2 = plant.g_mps2;
  return model;
}

analytic::BallModel ball_model(const PlantSpec& plant) {
  analytic::BallModel model;
  model.g_mps2 = plant.g_mps2;
  model.restitution = plant.restitution;
  return model;
}

PlantConstants controller_constants(const Scenario& scenario) {
  const PlantSpec& plant = scenario.plant;
  PlantConstants constants;
  constants.kind = plant.kind;
  constants.arm_count = plant.kind == PlantKind::kBall ? 1 : 2;
  constants.g_mps2 = scenario.controller.g_estimate_mps2;
  constants.restitution = scenario.controller.restitution_estimate;
  constants.theta_rad = scenario.controller.theta_estimate_rad;
  constants.pivot_separation_m = plant.pivot_separation_m;
  constants.arm_length_m = plant.arm_length_m;
  constants.arm_min = {plant.arm_min, plant.arm_min};
  constants.arm_max = {plant.arm_max, plant.arm_max};
  constants.tick_s = scenario.controller.tick_s;
  return constants;
}

controllers::ControllerSpec controller_spec(const Scenario& scenario) {
  controllers::ControllerSpec spec;
  spec.name = scenario.controller.name;
  spec.plugin_path = scenario.controller.plugin_path;
  spec.python_path = scenario.controller.python_path;
  spec.python_class = scenario.controller.python_class;
  spec.parameters = scenario.controller.parameters;
  spec.plugin_launch.isolation = scenario.controller.isolation;
  spec.plugin_launch.host.call_timeout_s = scenario.controller.call_timeout_s;
  spec.reference = scenario.reference;
  return spec;
}

}  // namespace wiper::scenario
