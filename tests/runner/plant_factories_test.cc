// One table of the pairs (plant kind, backend) a scenario may name and which
// run (scenario/backends.h), one table of factories (runner/plant_builder.h):
// a factory for exactly the pairs that run, and each builds its plant.
#include <gtest/gtest.h>

#include "runner/plant_builder.h"
#include "scenario/backends.h"

namespace wiper::runner {
namespace {

TEST(PlantFactories, OneFactoryForEachPairThatRuns) {
  for (const scenario::BackendEntry& entry : scenario::plant_backends()) {
    int factories = 0;
    for (const PlantFactoryEntry& factory : plant_factories())
      if (factory.kind == entry.kind && factory.backend == entry.backend) ++factories;
    EXPECT_EQ(factories, entry.runs ? 1 : 0) << to_string(entry.kind) << " " << to_string(entry.backend);
  }
  for (const PlantFactoryEntry& factory : plant_factories()) {
    const scenario::BackendEntry* entry = scenario::find_backend(factory.kind, factory.backend);
    ASSERT_NE(entry, nullptr) << to_string(factory.kind) << " " << to_string(factory.backend);
    EXPECT_TRUE(entry->runs);
    EXPECT_NE(factory.build, nullptr);
  }
}

TEST(PlantFactories, TheRefusalListsWhatRuns) {
  EXPECT_EQ(scenario::runnable_backends_text(),
            "physics, exact-planar or map (wiper), physics or exact (square-wedge), physics, exact or map (ball)");
}

}  // namespace
}  // namespace wiper::runner
