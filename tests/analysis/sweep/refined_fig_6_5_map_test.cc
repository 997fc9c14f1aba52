// LABEL long. Fig. 6.5(a) on the map B~ (sweeps/fig_6_5_map.yaml, 21 x 19)
// refined three levels against the whole grid at the finest spacing
// (161 x 145 = 23345 cells): the same boundary squares, from a quarter of the
// cells or fewer (docs/sweeps.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "analysis/sweep/sweep_files.h"
#include "cli/run_wiper.h"

namespace wiper::test {
namespace {

namespace fs = std::filesystem;

TEST(RefinedFig65Map, ThreeLevelsFindTheFineGridsBoundaryFromAQuarterOfItsCells) {
  const sweep::test::TempDir dir("refine-fig65");
  const std::string source = WIPER_SOURCE_DIR;
  std::string fine = sweep::test::read_file(source + "/sweeps/fig_6_5_map.yaml");
  const auto replace = [&fine](const std::string& from, const std::string& to) {
    const auto at = fine.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    fine.replace(at, from.size(), to);
  };
  replace("base: ../scenarios/", "base: " + source + "/scenarios/");
  replace("count: 21}", "count: 161}");
  replace("count: 19}", "count: 145}");
  const auto fine_file = dir.write("fig_6_5_map_fine.yaml", fine);
  const fs::path refined = dir.path() / "refined", whole = dir.path() / "whole";
  const CommandResult r = run_wiper("sweep " + source + "/sweeps/fig_6_5_map.yaml --refine 3 --out " +
                                    refined.string() + " --no-plot --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CommandResult w = run_wiper("sweep " + fine_file.string() + " --refine 0 --out " + whole.string() + " --no-plot");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const std::string boundary = read_text(refined / "boundary.csv");
  EXPECT_EQ(boundary, read_text(whole / "boundary.csv"));
  const auto summary = nlohmann::json::parse(read_text(refined / "sweep.json"));
  const int cells = summary["refinement"]["cells"].get<int>();
  EXPECT_EQ(summary["refinement"]["fine_grid_cells"].get<int>(), 23345);
  EXPECT_LE(cells * 4, 23345) << cells << " cells";
  std::cout << "refined: " << cells << " cells of 23345, "
            << std::count(boundary.begin(), boundary.end(), '\n') - 1 << " boundary squares\n";
}

}  // namespace
}  // namespace wiper::test
