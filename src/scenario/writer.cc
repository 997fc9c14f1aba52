#include "scenario/writer.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "core/parameter_error.h"
#include "core/units.h"
#include "scenario/fields.h"

namespace wiper::scenario {

std::string degrees_text(double radians) {
  // rad_to_deg(x) may be an ulp away from the degrees x came from; search the
  // neighbours for those that map back exactly, and keep the shortest text.
  const double centre = rad_to_deg(radians);
  std::string best = format_number(centre);
  bool found = deg_to_rad(centre) == radians;
  double up = centre, down = centre;
  for (int step = 0; step < 16; ++step) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    for (double candidate : {up, down}) {
      if (deg_to_rad(candidate) != radians) continue;
      const std::string text = format_number(candidate);
      if (!found || text.size() < best.size()) best = text;
      found = true;
    }
  }
  return best;
}

namespace {

using YAML::Key;
using YAML::Value;

std::string number(double value) { return format_number(value); }

void write_numbers(YAML::Emitter& out, const std::vector<double>& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double value : values) out << number(value);
  out << YAML::EndSeq;
}

// A section's fields that apply, in the list's order (fields.h).
template <class Spec, class Applies>
void write_fields(YAML::Emitter& out, const std::vector<Field<Spec>>& fields, const Spec& spec,
                  Applies applies) {
  for (const Field<Spec>& field : fields)
    if (applies(field)) out << Key << field.key << Value << field_text(field, spec);
}

void write_plant(YAML::Emitter& out, const PlantSpec& plant) {
  out << Key << "plant" << Value << YAML::BeginMap;
  out << Key << "kind" << Value << to_string(plant.kind);
  out << Key << "backend" << Value << to_string(plant.backend);
  write_fields(out, plant_fields(), plant,
               [&plant](const Field<PlantSpec>& field) { return plant_field_applies(field, plant); });
  out << YAML::EndMap;
}

void write_motors_and_sensor(YAML::Emitter& out, const Scenario& scenario) {
  if (scenario.plant.kind == PlantKind::kWiper) {
    out << Key << "motors" << Value << YAML::BeginMap;
    write_fields(out, motor_fields(), scenario.motors, [](const Field<MotorSpec>&) { return true; });
    out << YAML::EndMap;
  }
  const SensorSpec& sensor = scenario.sensor;
  out << Key << "sensor" << Value << YAML::BeginMap;
  write_fields(out, sensor_fields(), sensor,
               [&sensor](const Field<SensorSpec>& field) { return sensor_field_applies(field, sensor); });
  out << Key << "seed" << Value << sensor.seed();
  out << YAML::EndMap;
}

void write_controller(YAML::Emitter& out, const Scenario& scenario) {
  const ControllerSetup& controller = scenario.controller;
  out << Key << "controller" << Value << YAML::BeginMap;
  if (!controller.python_path.empty()) {
    // Always in its own process: isolation is not written, its timeout is.
    out << Key << "python" << Value << YAML::DoubleQuoted << controller.python_path;
    if (!controller.python_class.empty()) out << Key << "class" << Value << controller.python_class;
    out << Key << "call_timeout_s" << Value << number(controller.call_timeout_s);
  } else if (controller.plugin_path.empty()) {
    out << Key << "name" << Value << controller.name;
  } else {
    // The keys the reader takes only for a plugin, and call_timeout_s only in
    // its own process: written where they apply, so that the file reads back.
    out << Key << "plugin" << Value << YAML::DoubleQuoted << controller.plugin_path;
    out << Key << "isolation" << Value << controllers::to_string(controller.isolation);
    if (controller.isolation == controllers::PluginIsolation::kProcess)
      out << Key << "call_timeout_s" << Value << number(controller.call_timeout_s);
  }
  out << Key << "parameters" << Value << YAML::BeginMap;
  for (const auto& [name, text] : controller.parameters) out << Key << name << Value << text;
  out << YAML::EndMap;
  out << Key << "tick_s" << Value << number(controller.tick_s);
  out << Key << "restitution_estimate" << Value << number(controller.restitution_estimate);
  out << Key << "g_estimate_mps2" << Value << number(controller.g_estimate_mps2);
  if (scenario.plant.kind == PlantKind::kWiper)
    out << Key << "theta_estimate_deg" << Value << degrees_text(controller.theta_estimate_rad);
  out << YAML::EndMap;
}

void write_reference(YAML::Emitter& out, const Scenario& scenario) {
  if (scenario.reference.empty()) return;
  const bool wiper = scenario.plant.kind == PlantKind::kWiper;
  out << Key << "reference" << Value << YAML::BeginMap << Key << "segments" << Value << YAML::BeginSeq;
  for (const controllers::ReferenceSegment& segment : scenario.reference.segments()) {
    out << YAML::BeginMap;
    out << Key << "from_impact" << Value << segment.from_impact;
    if (wiper)
      out << Key << "position_ref_deg" << Value << degrees_text(segment.position_ref);
    else
      out << Key << "position_ref_m" << Value << number(segment.position_ref);
    out << Key << "velocity_ref_mps" << Value << number(segment.velocity_ref);
    out << Key << "flight_times_s" << Value;
    write_numbers(out, segment.flight_times_s);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void write_initial_and_stop(YAML::Emitter& out, const Scenario& scenario) {
  const InitialCondition& initial = scenario.initial;
  const bool ball = scenario.plant.kind == PlantKind::kBall;
  out << Key << "initial" << Value << YAML::BeginMap;
  if (initial.kind == InitialKind::kThrow) {
    out << Key << "throw" << Value << YAML::BeginMap;
    if (ball) {
      out << Key << "position_m" << Value << number(initial.position_m.at(0));
      out << Key << "velocity_mps" << Value << number(initial.velocity_mps.at(0));
    } else {
      out << Key << "position_m" << Value;
      write_numbers(out, initial.position_m);
      out << Key << "velocity_mps" << Value;
      write_numbers(out, initial.velocity_mps);
    }
    out << Key << "time_s" << Value << number(initial.time_s);
  } else {
    out << Key << "orbit" << Value << YAML::BeginMap << Key << "n" << Value << initial.n;
    if (!ball) out << Key << "m" << Value << initial.m;
    out << Key << "perturbation" << Value << number(initial.perturbation);
  }
  out << YAML::EndMap << YAML::EndMap;
  out << Key << "stop" << Value << YAML::BeginMap;
  if (scenario.stop.duration_s) out << Key << "duration_s" << Value << number(*scenario.stop.duration_s);
  if (scenario.stop.impacts) out << Key << "impacts" << Value << *scenario.stop.impacts;
  out << YAML::EndMap;
}

void write_output(YAML::Emitter& out, const OutputSpec& output) {
  out << Key << "output" << Value << YAML::BeginMap;
  out << Key << "directory" << Value << YAML::DoubleQuoted << output.directory;
  out << Key << "write" << Value << YAML::Flow << YAML::BeginSeq;
  for (OutputItem item : output.write) out << to_string(item);
  out << YAML::EndSeq;
  out << Key << "frame_rate_hz" << Value << number(output.frame_rate_hz);
  out << YAML::EndMap;
}

}  // namespace

std::string to_yaml(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::Comment("The resolved scenario: includes, --set overrides and defaults applied.");
  out << YAML::Newline << YAML::BeginMap;
  out << Key << "name" << Value << YAML::DoubleQuoted << scenario.name;
  out << Key << "description" << Value << YAML::DoubleQuoted << scenario.description;
  out << Key << "seed" << Value << scenario.seed;
  write_plant(out, scenario.plant);
  write_motors_and_sensor(out, scenario);
  write_controller(out, scenario);
  write_reference(out, scenario);
  write_initial_and_stop(out, scenario);
  write_output(out, scenario.output);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace wiper::scenario
