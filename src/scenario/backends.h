#pragma once
// Every (plant kind, backend) pair a scenario may name, in one table: the
// reader accepts the pairs listed, the loader's runnable check (loader.h)
// refuses those that do not run yet, and the plant builder
// (runner/plant_builder.cc) has one factory for each pair that runs
// (tests/runner/plant_factories_test.cc checks that the two agree).

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace wiper::scenario {

struct BackendEntry {
  PlantKind kind;
  Backend backend;
  bool runs;  // false: valid in a file, not yet simulated
};

const std::vector<BackendEntry>& plant_backends();
// The entry of a pair, or nullptr when the plant has no such backend.
const BackendEntry* find_backend(PlantKind kind, Backend backend);
// "physics, exact-planar or map (wiper), ...": the pairs that run.
std::string runnable_backends_text();

}  // namespace wiper::scenario
