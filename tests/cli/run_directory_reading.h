#pragma once
// Reading a run directory back in the end-to-end tests: the bundled scenarios'
// paths and the true impacts of impacts.csv.

#include <filesystem>
#include <string>
#include <vector>

#include "../csv_columns.h"
#include "run_wiper.h"

namespace wiper::test {

inline std::string bundled(const std::string& name) {
  return std::string(WIPER_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

struct Impact {
  double t_s, position_m;
  int arm;
};

// The true impacts of a run directory's impacts.csv.
inline std::vector<Impact> true_impacts(const std::filesystem::path& dir) {
  const CsvColumns csv(read_text(dir / "impacts.csv"));
  std::vector<Impact> impacts;
  for (size_t row = 0; row < csv.size(); ++row) {
    if (csv.text(row, "source") != "true") continue;
    impacts.push_back({csv.number(row, "t_s"), csv.number(row, "contact_position_m"),
                       std::stoi(csv.text(row, "arm"))});
  }
  return impacts;
}

}  // namespace wiper::test
