// Sweep files: grids and lists, evenly spaced values with exact ends, the
// stability map's defaults, and strict refusals located in the file.
#include "analysis/sweep/sweep_spec.h"

#include <gtest/gtest.h>

#include "scenario/scenario_error.h"

namespace wiper::sweep {
namespace {

SweepSpec parse(const std::string& text) { return parse_sweep(text, "dir/s.yaml"); }

std::string refusal(const std::string& text) {
  try {
    parse(text);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SweepSpec, GridWithEvenlySpacedValuesAndLists) {
  const SweepSpec spec = parse(
      "base: base.yaml\n"
      "grid:\n"
      "  plant.theta_deg: {from: 30, to: 50, count: 21}\n"
      "  controller.parameters.amplitude_deg: [5, 7, 9]\n");
  EXPECT_EQ(spec.name, "s");
  EXPECT_EQ(spec.base, std::filesystem::path("dir/base.yaml"));
  ASSERT_EQ(spec.grid.size(), 2u);
  ASSERT_EQ(spec.grid[0].values.size(), 21u);
  EXPECT_EQ(flow_text(spec.grid[0].values.front()), "30");
  EXPECT_EQ(flow_text(spec.grid[0].values[7]), "37");
  EXPECT_EQ(flow_text(spec.grid[0].values.back()), "50");
  EXPECT_EQ(flow_text(spec.grid[1].values[2]), "9");
  EXPECT_EQ(spec.cell_count(), 63);
  // The map's axes default to the grid's first two keys.
  EXPECT_EQ(spec.map.x_key, "plant.theta_deg");
  EXPECT_EQ(spec.map.y_key, "controller.parameters.amplitude_deg");
  EXPECT_EQ(spec.map.analytic, AnalyticRegion::kNone);
  EXPECT_EQ(spec.output_directory, "out/sweeps/s");
}

TEST(SweepSpec, EndsOfAnEvenGridAreExact) {
  const SweepSpec spec = parse("base: b.yaml\ngrid: {plant.restitution: {from: 0.1, to: 0.7, count: 7}}\n");
  EXPECT_EQ(flow_text(spec.grid[0].values.back()), "0.7");
  EXPECT_EQ(flow_text(spec.grid[0].values.front()), "0.1");
}

TEST(SweepSpec, ListOfCellsWithSequencesAndFixedValues) {
  const SweepSpec spec = parse(
      "name: thrown\nbase: /abs/base.yaml\n"
      "list:\n"
      "  - {initial.throw.position_m: [0, 0.5], plant.restitution: 0.6}\n"
      "  - {initial.throw.position_m: [0, 0.7]}\n"
      "set: {stop.impacts: 50}\n"
      "output: {directory: out/x}\n");
  EXPECT_EQ(spec.cell_count(), 2);
  EXPECT_EQ(spec.base, std::filesystem::path("/abs/base.yaml"));
  EXPECT_EQ(spec.list[0][0].value_text(), "[0, 0.5]");
  EXPECT_EQ(spec.varied_keys(), (std::vector<std::string>{"initial.throw.position_m", "plant.restitution"}));
  ASSERT_EQ(spec.fixed.size(), 1u);
  EXPECT_EQ(spec.fixed[0].key, "stop.impacts");
  EXPECT_EQ(spec.output_directory, "out/x");
}

TEST(SweepSpec, QuotedTextStaysText) {
  const SweepSpec spec = parse("base: b.yaml\ngrid: {controller.name: ['sinusoidal', \"a\\\"b\"]}\n");
  EXPECT_EQ(flow_text(spec.grid[0].values[0]), "\"sinusoidal\"");
  EXPECT_EQ(flow_text(spec.grid[0].values[1]), "\"a\\\"b\"");
}

// Found by fuzzing (tests/fuzz/regressions/sweep/): plain text that holds
// flow indicators, or nothing, was written unquoted and read back as
// something else ("a, b" as two items, an empty text as null).
TEST(SweepSpec, FlowTextOfAnyPlainTextReadsBackAsThatText) {
  const SweepSpec spec = parse("base: b.yaml\nlist:\n  - {description: !t , x: [1]}\n"
                               "  - description: a, [b] # c\n    x: {k: v}\n");
  EXPECT_EQ(spec.list[0][0].value_text(), "\"\"");
  EXPECT_EQ(spec.list[1][0].value_text(), "\"a, [b]\"");
  EXPECT_EQ(spec.list[1][1].value_text(), "{k: v}");  // simple tokens stay plain
  for (const auto& cell : spec.list)
    for (const Assignment& a : cell) {
      const scenario::Node again = scenario::parse_yaml(a.value_text(), "--set", false);
      EXPECT_EQ(flow_text(again), a.value_text());
    }
}

TEST(SweepSpec, UnknownKeyIsLocatedWithTheNearestKey) {
  EXPECT_EQ(refusal("base: b.yaml\ngird: {plant.theta_deg: [40]}\n"),
            "dir/s.yaml:2:1: gird: unknown key; expected one of: name, description, base, grid, list, set, "
            "derive, map, output; did you mean grid?");
}

TEST(SweepSpec, RefusesWhatCannotBeASweep) {
  EXPECT_NE(refusal("grid: {plant.theta_deg: [40]}\n").find("base: missing"), std::string::npos)
      << refusal("grid: {plant.theta_deg: [40]}\n");
  EXPECT_NE(refusal("base: b.yaml\n").find("grid"), std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {a: [1]}\nlist: [{a: 1}]\n").find("both grid and list"), std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {plant.theta_deg: []}\n").find("dir/s.yaml:2:25: grid.plant.theta_deg: an empty list"),
            std::string::npos)
      << refusal("base: b.yaml\ngrid: {plant.theta_deg: []}\n");
  EXPECT_NE(refusal("base: b.yaml\ngrid: {plant.theta_deg: {from: 1, to: 2}}\n").find("count"), std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {include: [a.yaml]}\n").find("not a scenario key path"), std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {a: [1], b: [2]}\nmap: {x: c}\n").find("not a key the sweep varies"),
            std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {a: [1]}\nmap: {analytic: period-one, n: 2, m: 1}\n").find("not period-one"),
            std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {a: [1]}\nderive: {throw_speed_scale: 1.1}\n").find("throw_at_orbit_apex"),
            std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {a: [1]}\nderive: {throw_at_orbit_apex: true, orbit_phases: true}\n")
                .find("derive.orbit_phases"),
            std::string::npos);
  EXPECT_NE(refusal("base: b.yaml\ngrid: {a: [1]}\nderive: {lever_exact_pivots: yes}\n").find("lever_exact_pivots"),
            std::string::npos);
}

TEST(SweepSpec, ReadsThePeriodTwoDerivations) {
  const SweepSpec spec =
      parse("base: b.yaml\ngrid: {a: [1]}\nderive: {orbit_phases: true, lever_exact_pivots: true}\n");
  EXPECT_TRUE(spec.derive.orbit_phases);
  EXPECT_TRUE(spec.derive.lever_exact_pivots);
  EXPECT_FALSE(spec.derive.throw_at_orbit_apex);
}

TEST(SweepSpec, PeriodTwoMapDefaultsToTheFirstPeriodTwoOrbit) {
  const SweepSpec spec = parse("base: b.yaml\ngrid: {a: [1], b: [2]}\nmap: {analytic: period-two}\n");
  EXPECT_EQ(spec.map.analytic, AnalyticRegion::kPeriodTwo);
  EXPECT_EQ(spec.map.n, 2);
  EXPECT_EQ(spec.map.m, 1);
  EXPECT_EQ(spec.map.model, AnalyticModel::kMap);  // B~ unless asked otherwise
}

TEST(SweepSpec, MapModelChoosesTheExactPlanarModel) {
  const SweepSpec spec =
      parse("base: b.yaml\ngrid: {a: [1], b: [2]}\nmap: {analytic: period-one, model: planar}\n");
  EXPECT_EQ(spec.map.model, AnalyticModel::kPlanar);
  const std::string refused =
      refusal("base: b.yaml\ngrid: {a: [1], b: [2]}\nmap: {analytic: period-one, model: exact}\n");
  EXPECT_NE(refused.find("dir/s.yaml:3"), std::string::npos) << refused;
  EXPECT_NE(refused.find("planar"), std::string::npos) << refused;
}

}  // namespace
}  // namespace wiper::sweep
