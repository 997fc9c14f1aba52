// The reference schedule: segments as in controllers/reference.h, or the
// shorthand for Fig. 7.1's schedule. Only a tracking controller takes one,
// and it must have one.
#include "core/units.h"
#include "scenario/sections.h"

namespace wiper::scenario {

namespace {

using controllers::ReferenceSegment;
constexpr Bound kOpen = Bound::kOpen, kClosed = Bound::kClosed;

ReferenceSegment read_segment(const Node& node, const std::string& path, const PlantSpec& plant,
                              const SourceLocation& fallback) {
  const bool wiper = plant.kind == PlantKind::kWiper;
  const MapReader segment(&node, path,
                          {"from_impact", "position_ref_m", "position_ref_deg", "velocity_ref_mps",
                           "flight_times_s"},
                          fallback);
  // The arm's position is an angle on Wiper, a length on the others.
  const std::string foreign = wiper ? "position_ref_m" : "position_ref_deg";
  segment.refuse(foreign, std::string("does not apply to the ") + to_string(plant.kind) + " plant",
                 wiper ? "position_ref_deg (the arm's angle at impact)"
                       : "position_ref_m (the arm's position at impact)");
  ReferenceSegment result;
  segment.require("from_impact", "the impact number from which the segment is in force");
  result.from_impact = static_cast<int>(segment.integer("from_impact", 1, 1000000000, 1));
  result.position_ref = wiper ? segment.degrees("position_ref_deg", {-90, 90, kClosed, kClosed, "deg"}, 0.0)
                              : segment.number("position_ref_m", {-10, 10, kClosed, kClosed, "m"}, 0.0);
  result.velocity_ref = segment.number("velocity_ref_mps", {-100, 100, kClosed, kClosed, "m/s"}, 0.0);
  result.flight_times_s = segment.numbers("flight_times_s", {0, 100, kOpen, kClosed, "s"});
  return result;
}

std::vector<ReferenceSegment> read_segments(const MapReader& reference, const PlantSpec& plant,
                                            const controllers::ControllerInfo* info) {
  const bool needs_flight_times = info && info->needs_flight_times;
  const Node& list = reference.require("segments", "a sequence of segments, or a preset");
  const std::string path = reference.key_path("segments");
  if (list.kind != Node::Kind::kSequence || list.items.empty())
    throw ScenarioError(list.where, path,
                        list.kind == Node::Kind::kSequence ? "no segment" : std::string("got ") + describe(list.kind),
                        "a sequence of at least one segment (from_impact, position_ref, ...)");
  std::vector<ReferenceSegment> segments;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    const Node& node = list.items[i];
    ReferenceSegment segment = read_segment(node, item, plant, list.where);
    if (!segments.empty() && segment.from_impact <= segments.back().from_impact)
      throw ScenarioError(node.entry("from_impact")->value.where, item + ".from_impact",
                          std::to_string(segment.from_impact) + " does not follow the previous segment's " +
                              std::to_string(segments.back().from_impact),
                          "segments in increasing order of from_impact");
    if (needs_flight_times && segment.flight_times_s.empty())
      throw ScenarioError(node.where, item + ".flight_times_s", "missing required key",
                          "a sequence of reference flight times in (0, 100] s: controller " +
                              info->name + " tracks them");
    segments.push_back(std::move(segment));
  }
  return segments;
}

}  // namespace

controllers::ReferenceSchedule read_reference(const MapReader& root, const PlantSpec& plant,
                                              const controllers::ControllerInfo* info) {
  const MapEntry* entry = root.entry("reference");
  if (info && info->needs_reference && !entry)
    throw ScenarioError(root.where(), "reference", "missing required key",
                        "a reference schedule: controller " + info->name + " tracks one");
  if (!entry) return {};
  if (info && !info->needs_reference)
    throw ScenarioError(entry->key_where, "reference", "controller " + info->name + " follows no reference",
                        "no reference section (or a tracking controller)");
  const bool needs_flight_times = info && info->needs_flight_times;
  const MapReader reference(&entry->value, "reference", {"preset", "half_period_s", "segments"},
                            root.where());
  controllers::ReferenceSchedule schedule;
  if (reference.get("preset")) {
    reference.choice("preset", {"figure-7.1"}, std::nullopt);
    reference.refuse("segments", "given with reference.preset", "either a preset or segments");
    reference.require("half_period_s", "the period-one flight time pi / omega of Fig. 7.1, in s");
    schedule = controllers::ReferenceSchedule::figure_7_1(
        reference.number("half_period_s", {0, 100, kOpen, kClosed, "s"}, 1.0));
  } else {
    reference.refuse("half_period_s", "given without reference.preset", "half_period_s only with a preset");
    schedule = controllers::ReferenceSchedule(read_segments(reference, plant, info));
  }
  try {  // the controllers' own check, which the registry repeats at creation
    controllers::validate(schedule, needs_flight_times);
  } catch (const ParameterError& error) {
    throw ScenarioError(reference.where(), "reference", error.what(), "a valid reference schedule");
  }
  return schedule;
}

}  // namespace wiper::scenario
