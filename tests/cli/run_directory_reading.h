#pragma once
// Reading a run directory back in the end-to-end tests: the bundled scenarios'
// paths and the true impacts of impacts.csv.

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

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
  std::istringstream csv(read_text(dir / "impacts.csv"));
  std::string line;
  std::getline(csv, line);  // header
  std::vector<Impact> impacts;
  while (std::getline(csv, line)) {
    if (line.rfind("true,", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    impacts.push_back({std::stod(cells[2]), std::stod(cells[4]), std::stoi(cells[3])});
  }
  return impacts;
}

}  // namespace wiper::test
