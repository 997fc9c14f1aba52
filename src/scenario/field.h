#pragma once
// One key of a scenario section, described once (internal to the loader):
// its name in the file, unit, range, default and meaning, the plants or
// sensor kinds it applies to, and where its value lives in the typed spec.
// The section's field list (fields.h) is what the reader reads, what the
// resolved-scenario writer writes, in the same order, and what the tables of
// docs/scenarios.md show (fields_doc_test.cc checks them against the lists).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "scenario/reader.h"
#include "scenario/writer.h"

namespace wiper::scenario {

template <class Spec>
struct Field {
  enum class Type {
    kNumber,   // a number in the file's unit, as is
    kDegrees,  // degrees in the file, radians in the spec
    kChoice,   // one of `choices`
  };
  std::string key;
  Type type = Type::kNumber;
  Range range;                     // kNumber, kDegrees: in the file's unit (range.unit)
  std::optional<double> fallback;  // in the file's unit; none: the section sets the default
  std::optional<double> physics_fallback;  // the physics backend's own default (plant only)
  std::vector<std::string> choices;        // kChoice
  std::string fallback_choice;             // kChoice
  std::string meaning;
  // Which plant kinds (plant, by PlantKind) or sensor kinds (sensor, by
  // SensorKind) it applies to: bit i for the enum's value i.
  unsigned kinds = ~0u;
  bool physics_only = false;  // plant: meaningless for the analytic backends
  // Docs only: what the default is when `fallback` is none, and a check the
  // section makes beyond the range.
  std::string fallback_text, range_note;
  // Where the value lives (captureless lambdas).
  double& (*number)(Spec&) = nullptr;
  std::string (*get_choice)(const Spec&) = nullptr;
  void (*set_choice)(Spec&, const std::string&) = nullptr;

  bool applies_to_kind(unsigned kind) const { return (kinds >> kind) & 1u; }
};

template <class Spec>
std::vector<std::string> field_keys(const std::vector<Field<Spec>>& fields) {
  std::vector<std::string> keys;
  for (const Field<Spec>& field : fields) keys.push_back(field.key);
  return keys;
}

// Reads one field into `spec` (the key is present or takes its default).
template <class Spec>
void read_field(const MapReader& section, const Field<Spec>& field, Spec& spec, bool physics) {
  using Type = typename Field<Spec>::Type;
  if (field.type == Type::kChoice) {
    field.set_choice(spec, section.choice(field.key, field.choices, field.fallback_choice));
    return;
  }
  double& value = field.number(spec);
  const std::optional<double> fallback = physics && field.physics_fallback ? field.physics_fallback : field.fallback;
  if (field.type == Type::kDegrees) {
    // A section-set default is already in radians.
    const std::optional<double> given = section.optional_number(field.key, field.range);
    if (given) value = deg_to_rad(*given);
    else if (fallback) value = deg_to_rad(*fallback);
    return;
  }
  value = fallback ? section.number(field.key, field.range, *fallback)
                   : section.optional_number(field.key, field.range).value_or(value);
}

// The value as the resolved scenario writes it.
template <class Spec>
std::string field_text(const Field<Spec>& field, const Spec& spec) {
  using Type = typename Field<Spec>::Type;
  if (field.type == Type::kChoice) return field.get_choice(spec);
  Spec copy = spec;  // the accessor is shared with the reader
  const double value = field.number(copy);
  return field.type == Type::kDegrees ? degrees_text(value) : format_number(value);
}

}  // namespace wiper::scenario
