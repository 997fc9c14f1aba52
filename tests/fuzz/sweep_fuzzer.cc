// Fuzzes the sweep loader (analysis/sweep/sweep_spec.h) on text as a sweep
// file would hold it. The base scenario is named, not read: that is
// cell_plan.h's job.
//
// Promises checked, beyond not crashing, leaking or hanging:
//   - every refusal is a ScenarioError (a ParameterError);
//   - an accepted sweep has between 1 and 1000000 cells;
//   - every value the sweep will --set onto a cell, written as flow YAML
//     (flow_text), parses back to the same value (sweep_spec.h): the same
//     tree of the same texts, plain where it was plain, except that plain
//     text that is no simple token (a number, a name) may come back quoted,
//     which means the same to the scenario reader.

#include <cctype>
#include <string>

#include "analysis/sweep/sweep_spec.h"
#include "core/parameter_error.h"
#include "fuzz_support.h"

namespace {

using namespace wiper;

bool simple_token(const std::string& text) {
  if (text.empty() || text == "-") return false;
  for (const char c : text)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-' && c != '+') return false;
  return true;
}

bool same_meaning(const scenario::Node& a, const scenario::Node& b) {
  if (a.kind != b.kind || a.scalar != b.scalar) return false;
  if (a.quoted != b.quoted && (a.quoted || simple_token(a.scalar))) return false;
  if (a.items.size() != b.items.size() || a.entries.size() != b.entries.size()) return false;
  for (std::size_t i = 0; i < a.items.size(); ++i)
    if (!same_meaning(a.items[i], b.items[i])) return false;
  for (std::size_t i = 0; i < a.entries.size(); ++i)
    if (a.entries[i].key != b.entries[i].key || !same_meaning(a.entries[i].value, b.entries[i].value)) return false;
  return true;
}

void check_flow_text(const scenario::Node& value) {
  const std::string text = sweep::flow_text(value);
  scenario::Node again;
  try {
    again = scenario::parse_yaml(text, "--set", false);
  } catch (const ParameterError& error) {
    fuzz::broken("flow_text parses", std::string(error.what()).append("\n--- text: ").append(text));
  }
  if (!same_meaning(value, again))
    fuzz::broken("flow_text parses back to the same value", std::string("--- text: ").append(text));
}

void check_spec(const sweep::SweepSpec& spec) {
  const int cells = spec.cell_count();
  if (cells < 1 || cells > 1000000) fuzz::broken("1 to 1000000 cells", std::to_string(cells));
  for (const sweep::Axis& axis : spec.grid)
    for (const scenario::Node& value : axis.values) check_flow_text(value);
  for (const auto& cell : spec.list)
    for (const sweep::Assignment& assignment : cell) check_flow_text(assignment.value);
  for (const sweep::Assignment& assignment : spec.fixed) check_flow_text(assignment.value);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sweep::SweepSpec spec;
  try {
    spec = sweep::parse_sweep(fuzz::as_text(data, size), "sweeps/fuzz.yaml");
  } catch (const ParameterError&) {
    return 0;
  }
  check_spec(spec);
  return 0;
}
