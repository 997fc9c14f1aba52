// The sensor section, read from its field list (fields.h): `kind` first, as
// it decides which keys apply, then that kind's keys, then the seed.
#include <limits>

#include "scenario/fields.h"
#include "scenario/sections.h"

namespace wiper::scenario {

namespace {

// Only the full physics plant of Wiper moves its arms as masses that the
// impacts kick (physics::ArmStepTap): the analytic plants and the ideal mode
// impose the arms' motion, and the other plants' physics has no tap.
bool feeds_accelerometer(const PlantSpec& plant) {
  return plant.kind == PlantKind::kWiper && plant.backend == Backend::kPhysics && !plant.ideal_physics;
}

}  // namespace

SensorSpec read_sensor(const MapReader& root, const PlantSpec& plant, std::uint64_t scenario_seed) {
  const std::vector<Field<SensorSpec>>& fields = sensor_fields();
  std::vector<std::string> keys = field_keys(fields);
  keys.push_back("seed");
  const MapReader sensor(root.get("sensor"), "sensor", keys, root.where());
  SensorSpec spec;
  read_field(sensor, fields.front(), spec, false);  // kind
  const std::string kind_name = to_string(spec.kind);
  std::vector<std::string> own;
  for (const Field<SensorSpec>& field : fields)
    if (sensor_field_applies(field, spec)) own.push_back(field.key);
  own.push_back("seed");
  for (const Field<SensorSpec>& field : fields)
    if (!sensor_field_applies(field, spec))
      sensor.refuse(field.key, "does not apply to the " + kind_name + " sensor",
                    "a key of the " + kind_name + " sensor: " + join(own));
  if (spec.kind == SensorKind::kAccelerometer && !feeds_accelerometer(plant))
    sensor.fail("kind",
                std::string("the accelerometer hears the arms' motion, which the ") + to_string(plant.kind) +
                    " plant's " + to_string(plant.backend) + " backend" +
                    (plant.ideal_physics ? " in ideal mode" : "") + " does not simulate",
                "kind: contact, or the wiper plant on backend: physics with physics_mode: full");
  for (std::size_t i = 1; i < fields.size(); ++i)
    if (sensor_field_applies(fields[i], spec)) read_field(sensor, fields[i], spec, false);
  const auto seed = static_cast<std::uint64_t>(
      sensor.integer("seed", 0, std::numeric_limits<long long>::max(), static_cast<long long>(scenario_seed)));
  spec.contact.seed = spec.accelerometer.seed = seed;
  try {
    if (spec.kind == SensorKind::kContact) spec.contact.validate();
    else spec.accelerometer.validate();
  } catch (const ParameterError& error) {
    throw ScenarioError(sensor.where(), "sensor", error.what(), "a valid impact sensor");
  }
  return spec;
}

}  // namespace wiper::scenario
