// Includes (deep merge, relative paths, ~ removes) and --set overrides
// (apply_override): what wins, what is created, and that a wrong key given on
// the command line is refused exactly as in a file, located at the --set.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/units.h"
#include "scenario/loader.h"

namespace wiper::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = WIPER_SCENARIO_TEST_DIR;

Node tree_of(const std::string& text) { return parse_yaml(text, "test.yaml"); }

const Node& at(const Node& tree, std::initializer_list<const char*> keys) {
  const Node* node = &tree;
  for (const char* key : keys) {
    const MapEntry* entry = node->entry(key);
    if (!entry) throw std::runtime_error(std::string("no key ") + key);
    node = &entry->value;
  }
  return *node;
}

TEST(ScenarioInclude, TheIncludingFileOverridesItsBaseKeyByKey) {
  const Scenario child = load_scenario(kDir / "include/child.yaml");
  EXPECT_EQ(child.plant.restitution, 0.6);                      // overridden
  EXPECT_EQ(child.plant.theta_rad, deg_to_rad(40.0));           // from the base
  EXPECT_EQ(child.sensor.contact.latency_s, 0.002);                     // a whole section from the base
  EXPECT_EQ(child.controller.parameters.at("amplitude_deg"), "10");
  EXPECT_EQ(child.controller.parameters.at("omega_radps"), "3.4557519189487724");
  EXPECT_EQ(child.controller.restitution_estimate, 0.6);        // follows the merged true e
  EXPECT_EQ(child.initial.kind, InitialKind::kOrbit);           // throw: ~ removed the base's
  EXPECT_EQ(child.name, "child");
}

TEST(ScenarioInclude, IncludesNestAndResolveRelativeToTheIncludingFile) {
  const Scenario grandchild = load_scenario(kDir / "include/nested/grandchild.yaml");
  EXPECT_EQ(grandchild.stop.impacts, 50);
  EXPECT_EQ(grandchild.stop.duration_s, 10.0);
  EXPECT_EQ(grandchild.plant.restitution, 0.6);  // from child.yaml
  EXPECT_EQ(grandchild.initial.kind, InitialKind::kOrbit);
}

TEST(ScenarioInclude, LocationsStayWithTheFileThatGaveTheValue) {
  const Node tree = load_tree(kDir / "include/child.yaml");
  EXPECT_EQ(at(tree, {"plant", "restitution"}).where.file, (kDir / "include/child.yaml").string());
  EXPECT_EQ(at(tree, {"plant", "theta_deg"}).where.file, (kDir / "include/base.yaml").string());
  EXPECT_EQ(at(tree, {"plant", "theta_deg"}).where.line, 5);
  EXPECT_EQ(tree.entry("include"), nullptr);  // consumed
}

TEST(ScenarioMerge, MapsMergeSequencesAndScalarsAreReplacedNullRemoves) {
  Node base = tree_of("a: {x: 1, y: [1, 2, 3]}\nb: 2\nc: 3\n");
  merge_into(base, tree_of("a: {y: [9], z: 4}\nb: {now: map}\nc: ~\n"));
  EXPECT_EQ(at(base, {"a", "x"}).scalar, "1");
  ASSERT_EQ(at(base, {"a", "y"}).items.size(), 1u);
  EXPECT_EQ(at(base, {"a", "y"}).items[0].scalar, "9");
  EXPECT_EQ(at(base, {"a", "z"}).scalar, "4");
  EXPECT_EQ(at(base, {"b", "now"}).scalar, "map");
  EXPECT_EQ(base.entry("c"), nullptr);
}

TEST(ScenarioOverride, SetsCreatesIndexesAndRemoves) {
  Node tree = tree_of("plant: {kind: wiper}\nreference:\n  segments:\n    - {from_impact: 1}\n");
  apply_override(tree, "plant.restitution", "0.5");
  apply_override(tree, "controller.parameters.kappa_fb=0.3");
  apply_override(tree, "reference.segments[0].from_impact=2");
  apply_override(tree, "initial.throw.position_m=[0, 0.5]");
  apply_override(tree, "plant.kind=");
  EXPECT_EQ(at(tree, {"plant", "restitution"}).scalar, "0.5");
  EXPECT_EQ(at(tree, {"controller", "parameters", "kappa_fb"}).scalar, "0.3");
  EXPECT_EQ(at(tree, {"controller", "parameters", "kappa_fb"}).where.text(),
            "--set controller.parameters.kappa_fb=0.3");
  EXPECT_EQ(at(tree, {"reference", "segments"}).items[0].entry("from_impact")->value.scalar, "2");
  EXPECT_EQ(at(tree, {"initial", "throw", "position_m"}).items.size(), 2u);
  EXPECT_EQ(at(tree, {"plant"}).entry("kind"), nullptr);
}

TEST(ScenarioOverride, RefusesPathsThatCannotBeSet) {
  Node tree = tree_of("plant: {kind: wiper}\nlist: [1]\n");
  auto refusal = [&](const std::string& assignment) {
    try {
      apply_override(tree, assignment);
    } catch (const ScenarioError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("list[3]=1"),
            "--set list[3]=1: list[3]: no such sequence item; expected an index of an existing sequence item");
  EXPECT_EQ(refusal("plant..kind=1"),
            "--set plant..kind=1: plant..kind: not a key path; expected dotted keys, with [i] for a "
            "sequence item (plant.restitution=0.5)");
  EXPECT_EQ(refusal("include=base.yaml"),
            "--set include=base.yaml: include: includes cannot be set from the command line; expected "
            "a scenario key (docs/scenarios.md)");
  EXPECT_EQ(refusal("plant.restitution=[0.5"),
            "--set plant.restitution=[0.5: not valid YAML: end of sequence flow not found; expected a "
            "YAML text file (docs/scenarios.md)");
}

TEST(ScenarioOverride, TheCommandLineWinsOverEveryFile) {
  const Scenario s = load_scenario(kDir / "include/nested/grandchild.yaml",
                                   {{"plant.restitution=0.55", "stop.duration_s="}, false});
  EXPECT_EQ(s.plant.restitution, 0.55);
  EXPECT_FALSE(s.stop.duration_s);
  EXPECT_EQ(s.stop.impacts, 50);
}

// The same misspelling in a file and on the command line: the same refusal,
// each at its own source.
TEST(ScenarioOverride, AWrongKeyIsRefusedAsInAFile) {
  auto error_of = [](const std::string& file, std::vector<std::string> overrides) {
    try {
      load_scenario(kDir / file, {std::move(overrides), false});
    } catch (const ScenarioError& error) {
      return error;
    }
    throw std::runtime_error("accepted");
  };
  const ScenarioError in_file = error_of("malformed/unknown_controller_parameter.yaml", {});
  const ScenarioError on_line = error_of("include/base.yaml", {"controller.parameters.omega_radp=3"});
  EXPECT_EQ(in_file.key_path(), on_line.key_path());
  EXPECT_EQ(in_file.problem(), on_line.problem());
  EXPECT_EQ(in_file.expected(), on_line.expected());
  EXPECT_EQ(on_line.suggestion(), "omega_radps");
  EXPECT_EQ(in_file.suggestion(), "omega_radps");
  EXPECT_EQ(in_file.where().line, 4);
  EXPECT_EQ(on_line.where().text(), "--set controller.parameters.omega_radp=3");
}

}  // namespace
}  // namespace wiper::scenario
