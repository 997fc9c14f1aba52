// docs/scenarios.md's tables of the plant, motors and sensor sections are the
// field lists (scenario/fields.h) printed: each must appear in the docs
// verbatim, so that a key, default, range or meaning changed in one place and
// not the other fails here. On failure the message is the table to paste.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "scenario/fields.h"

namespace wiper::scenario {
namespace {

std::string docs() {
  std::ifstream stream(std::string(WIPER_SCENARIO_TEST_DIR) + "/../../docs/scenarios.md");
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

TEST(ScenarioFields, TheDocsTablesAreTheFieldLists) {
  const std::string text = docs();
  ASSERT_FALSE(text.empty());
  for (const char* section : {"plant", "motors", "sensor"}) {
    const std::string table = markdown_table(section);
    EXPECT_NE(text.find(table), std::string::npos)
        << "docs/scenarios.md lacks the " << section << " table of scenario/fields.cc:\n" << table;
  }
}

TEST(ScenarioFields, EveryFieldHasAMeaningAndItsDefaultInItsRange) {
  const auto check = [](const auto& fields) {
    for (const auto& field : fields) {
      SCOPED_TRACE(field.key);
      EXPECT_FALSE(field.meaning.empty());
      if (field.fallback) {
        EXPECT_TRUE(field.range.contains(*field.fallback));
      }
      if (field.physics_fallback) {
        EXPECT_TRUE(field.range.contains(*field.physics_fallback));
      }
    }
  };
  check(plant_fields());
  check(motor_fields());
  check(sensor_fields());
}

}  // namespace
}  // namespace wiper::scenario
