// Fuzzes the scenario loader (scenario/tree.h, source.h, loader.h, writer.h)
// on text as a scenario file would hold it. Lines at the top of the form
// "#set key.path=value" (YAML comments) are applied as --set overrides, so
// that the override path is fuzzed too.
//
// Promises checked, beyond not crashing, leaking or hanging:
//   - every refusal is a ScenarioError (or the ParameterError it derives
//     from); any other exception escapes and libFuzzer reports it;
//   - a scenario that loads writes (to_yaml) a text that loads again to a
//     scenario that writes the same text (writer.h: "loadable again to the
//     same Scenario").

#include <sstream>
#include <string>
#include <vector>

#include "core/parameter_error.h"
#include "fuzz_support.h"
#include "scenario/loader.h"
#include "scenario/source.h"
#include "scenario/tree.h"
#include "scenario/writer.h"

namespace {

using namespace wiper;

std::vector<std::string> override_lines(const std::string& text) {
  std::vector<std::string> overrides;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line) && line.rfind("#set ", 0) == 0) overrides.push_back(line.substr(5));
  return overrides;
}

void check_round_trip(const scenario::Scenario& loaded) {
  const std::string written = wiper::scenario::to_yaml(loaded);
  std::string again;
  try {
    const scenario::Node tree = scenario::parse_yaml(written, "written.yaml");
    again = scenario::to_yaml(scenario::scenario_from_tree(tree, "written"));
  } catch (const ParameterError& error) {
    fuzz::broken("a written scenario loads again", std::string(error.what()).append("\n--- written:\n").append(written));
  }
  if (again != written)
    fuzz::broken("a written scenario loads to the same scenario",
                 std::string("--- first:\n").append(written).append("--- second:\n").append(again));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::as_text(data, size);
  scenario::Scenario loaded;
  try {
    scenario::Node tree = scenario::parse_yaml(text, "fuzz.yaml");
    for (const std::string& assignment : override_lines(text)) scenario::apply_override(tree, assignment);
    loaded = scenario::scenario_from_tree(tree, "fuzz");
  } catch (const ParameterError&) {
    return 0;  // refused, as it should be, with a located message
  }
  check_round_trip(loaded);
  return 0;
}
