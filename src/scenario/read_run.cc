// The run's start and end, and what it writes: the initial condition (a throw
// or an orbit's fixed point), the stop condition, the outputs.
#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "scenario/sections.h"

namespace wiper::scenario {

namespace {

constexpr Bound kOpen = Bound::kOpen, kClosed = Bound::kClosed;
const Range kPosition{-10, 10, kClosed, kClosed, "m"};
const Range kVelocity{-100, 100, kClosed, kClosed, "m/s"};

std::vector<double> read_pair(const MapReader& reader, const std::string& key, const Range& range) {
  const std::vector<double> values = reader.numbers(key, range);
  if (values.size() != 2)
    reader.fail(key, "got " + std::to_string(values.size()) + (values.size() == 1 ? " number" : " numbers"),
                "two numbers [x, y] in " + range.text() + " (the table plane)");
  return values;
}

// The puck's centre must start strictly between the arms, at least its radius
// from each: (p - pivot) . inward normal > r for both (planar_model.h's frame).
void check_inside_wedge(const MapReader& throw_reader, const PlantSpec& plant,
                        const std::vector<double>& p) {
  const double half_d = plant.kind == PlantKind::kWiper ? plant.pivot_separation_m / 2 : 0.0;
  const double s = std::sin(plant.theta_rad), c = std::cos(plant.theta_rad);
  const double right = -(p[0] - half_d) * c + p[1] * s;
  const double left = (p[0] + half_d) * c + p[1] * s;
  if (right > plant.puck_radius_m && left > plant.puck_radius_m) return;
  throw_reader.fail("position_m",
                    "(" + format_number(p[0]) + ", " + format_number(p[1]) + ") m is outside the wedge",
                    "a point between the arms, farther than puck_radius_m from each");
}

InitialCondition read_throw(const MapReader& initial, const PlantSpec& plant) {
  const MapReader thrown(initial.get("throw"), initial.key_path("throw"),
                         {"position_m", "velocity_mps", "time_s"}, initial.where());
  InitialCondition result;
  result.kind = InitialKind::kThrow;
  result.time_s = thrown.number("time_s", {0, 1e6, kClosed, kClosed, "s"}, 0.0);
  if (plant.kind == PlantKind::kBall) {
    thrown.require("position_m", "the ball's height above the paddle, in [0, 100] m");
    result.position_m = {thrown.number("position_m", {0, 100, kClosed, kClosed, "m"}, 0.0)};
    result.velocity_mps = {thrown.number("velocity_mps", kVelocity, 0.0)};
    return result;
  }
  thrown.require("position_m", "two numbers [x, y] in " + kPosition.text() + " (the table plane)");
  result.position_m = read_pair(thrown, "position_m", kPosition);
  result.velocity_mps = thrown.get("velocity_mps") ? read_pair(thrown, "velocity_mps", kVelocity)
                                                   : std::vector<double>{0.0, 0.0};
  check_inside_wedge(thrown, plant, result.position_m);
  return result;
}

InitialCondition read_orbit(const MapReader& initial, const PlantSpec& plant) {
  const MapReader orbit(initial.get("orbit"), initial.key_path("orbit"), {"n", "m", "perturbation"},
                        initial.where());
  InitialCondition result;
  result.kind = InitialKind::kOrbit;
  result.n = static_cast<int>(orbit.integer("n", 1, 50, 1));
  if (plant.kind == PlantKind::kBall) {
    orbit.refuse("m", "does not apply to the ball plant", "n alone (the period-n orbit of (3.7))");
  } else {
    result.m = static_cast<int>(orbit.integer("m", 1, 50, 1));
    if (result.m > result.n)
      orbit.fail("m", std::to_string(result.m) + " is above n = " + std::to_string(result.n),
                 "m in [1, n] (Section 6.4)");
  }
  result.perturbation = orbit.number("perturbation", {-0.5, 0.5, kClosed, kClosed, ""}, 0.0);
  return result;
}

}  // namespace

InitialCondition read_initial(const MapReader& root, const PlantSpec& plant) {
  const MapReader initial(&root.require("initial", "a map with a throw or an orbit"), "initial",
                          {"throw", "orbit"}, root.where());
  if (initial.get("throw") && initial.get("orbit"))
    initial.fail("orbit", "given with initial.throw", "either a throw or an orbit, not both");
  if (initial.get("throw")) return read_throw(initial, plant);
  if (initial.get("orbit")) return read_orbit(initial, plant);
  throw ScenarioError(initial.where(), "initial", "neither throw nor orbit",
                      "a throw (position_m, velocity_mps) or an orbit (n, m, perturbation)");
}

StopCondition read_stop(const MapReader& root) {
  const MapReader stop(&root.require("stop", "a map with duration_s, impacts, or both"), "stop",
                       {"duration_s", "impacts"}, root.where());
  StopCondition result;
  result.duration_s = stop.optional_number("duration_s", {0, 1e6, kOpen, kClosed, "s"});
  result.impacts = stop.optional_integer("impacts", 1, 1000000000);
  if (!result.duration_s && !result.impacts)
    throw ScenarioError(stop.where(), "stop", "neither duration_s nor impacts",
                        "duration_s, impacts, or both (the run stops at the first reached)");
  return result;
}

OutputSpec read_output(const MapReader& root, const std::string& name) {
  const MapReader output(root.get("output"), "output", {"directory", "write", "frame_rate_hz"},
                         root.where());
  OutputSpec result;
  result.directory = output.text("directory", "out/" + name);
  if (result.directory.empty())
    output.fail("directory", "an empty directory", "a directory, relative to the working directory");
  result.frame_rate_hz = output.number("frame_rate_hz", {0, 1000, kOpen, kClosed, "Hz"}, 30.0);
  const Node* write = output.get("write");
  if (!write) {
    result.write = {OutputItem::kImpacts, OutputItem::kDetections, OutputItem::kSummary};
    return result;
  }
  const std::string path = output.key_path("write");
  if (write->kind != Node::Kind::kSequence)
    throw ScenarioError(write->where, path, std::string("got ") + describe(write->kind),
                        "a sequence of: " + join(output_item_names()));
  for (std::size_t i = 0; i < write->items.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    const OutputItem item = output_item_from(read_choice(write->items[i], item_path, output_item_names()));
    if (std::find(result.write.begin(), result.write.end(), item) != result.write.end())
      throw ScenarioError(write->items[i].where, item_path,
                          std::string(to_string(item)) + " is listed twice", "each output once");
    result.write.push_back(item);
  }
  return result;
}

}  // namespace wiper::scenario
