// Cell records: written whole, read back to the same bytes, stale or broken
// records not counted as finished.
#include "analysis/sweep/cell_store.h"

#include <gtest/gtest.h>

#include "sweep_files.h"

namespace wiper::sweep {
namespace {

PlannedCell planned(int index, const std::string& hash) {
  PlannedCell cell;
  cell.index = index;
  cell.hash = hash;
  cell.values = {{"plant.theta_deg", "40"}};
  return cell;
}

CellResult finished(const PlannedCell& cell) {
  CellResult c = unrun_cell(cell, "completed", "");
  c.verdict = "stabilised";
  c.true_impacts = 100;
  c.end_time_s = 77.1;
  c.steady.impacts = 25;
  c.steady.flight_mean_s = 0.7712353170051065;
  c.steady.position_mean_m[1] = 0.7;
  return c;
}

TEST(CellStore, RoundTripKeepsTheBytes) {
  const test::TempDir dir("store-round");
  const PlannedCell cell = planned(12, "00ff00ff00ff00ff");
  write_cell(dir.path(), finished(cell));
  const std::string bytes = test::read_file(cell_path(dir.path(), 12));
  const auto back = finished_cell(dir.path(), cell);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->steady.flight_mean_s, 0.7712353170051065);
  EXPECT_TRUE(std::isnan(back->steady.position_mean_m[0]));  // NaN survives as null
  write_cell(dir.path(), *back);
  EXPECT_EQ(test::read_file(cell_path(dir.path(), 12)), bytes);
  EXPECT_FALSE(std::filesystem::exists(cell_path(dir.path(), 12).string() + ".partial"));
}

TEST(CellStore, StaleOrBrokenRecordsAreNotFinished) {
  const test::TempDir dir("store-stale");
  const PlannedCell cell = planned(3, "1111111111111111");
  write_cell(dir.path(), finished(cell));
  EXPECT_FALSE(finished_cell(dir.path(), planned(3, "2222222222222222")));  // the sweep file changed
  EXPECT_FALSE(finished_cell(dir.path(), planned(4, "1111111111111111")));  // no record
  dir.write("cells/5.json", "{\"index\": 5, \"hash\": ");
  EXPECT_FALSE(read_cell(dir.path(), 5));
  dir.write("cells/6.json", test::read_file(cell_path(dir.path(), 3)));  // a record of cell 3 under 6
  EXPECT_FALSE(read_cell(dir.path(), 6));
}

}  // namespace
}  // namespace wiper::sweep
