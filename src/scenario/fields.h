#pragma once
// The field lists of the scenario's flat sections (field.h), each key listed
// once: plant, motors and sensor. read_plant.cc and read_sensor.cc read them,
// writer.cc writes them, and the tables of docs/scenarios.md are these lists
// printed (markdown_table; tests/scenario/fields_doc_test.cc compares).

#include <string>
#include <vector>

#include "scenario/field.h"
#include "scenario/scenario.h"

namespace wiper::scenario {

// The bit of a kind in Field::kinds.
constexpr unsigned kind_bit(PlantKind kind) { return 1u << static_cast<unsigned>(kind); }
constexpr unsigned kind_bit(SensorKind kind) { return 1u << static_cast<unsigned>(kind); }

// After `kind` and `backend`, which the reader reads first.
const std::vector<Field<PlantSpec>>& plant_fields();
const std::vector<Field<MotorSpec>>& motor_fields();
// `kind` first; `seed` (an integer defaulting to the scenario's) follows them.
const std::vector<Field<SensorSpec>>& sensor_fields();

// Is the plant field read (and written) for this plant? A field of another
// plant kind is refused as foreign, a physics-only field on an analytic
// backend as such.
bool plant_field_applies(const Field<PlantSpec>& field, const PlantSpec& plant);
bool sensor_field_applies(const Field<SensorSpec>& field, const SensorSpec& sensor);

// The docs' table of a section ("plant", "motors" or "sensor"), in Markdown.
std::string markdown_table(const std::string& section);

}  // namespace wiper::scenario
