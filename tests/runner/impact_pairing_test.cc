// The recorded states pair with the true impacts by instant and arm, whatever
// the two lists' lengths: a true impact without a record gets none.
#include "runner/impact_pairing.h"

#include <gtest/gtest.h>

namespace wiper::runner {
namespace {

TrueImpact impact(double t_s, int arm) {
  TrueImpact i;
  i.t_s = t_s;
  i.arm = arm;
  return i;
}

ImpactRecord states(double t_s, int arm, double x_m) {
  ImpactRecord s;
  s.truth.t_s = t_s;
  s.truth.arm = arm;
  s.after.position.x() = x_m;
  return s;
}

TEST(RecordsByImpact, PairsEqualListsInOrder) {
  const std::vector<TrueImpact> impacts = {impact(1, 0), impact(2, 1), impact(3, 0)};
  const std::vector<ImpactRecord> recorded = {states(1, 0, 10), states(2, 1, 20), states(3, 0, 30)};
  const auto paired = records_by_impact(impacts, recorded);
  ASSERT_EQ(paired.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(paired[k], &recorded[k]) << k;
}

TEST(RecordsByImpact, ImpactsWithoutARecordGetNone) {
  const std::vector<TrueImpact> impacts = {impact(1, 0), impact(2, 1), impact(3, 0), impact(4, 1)};
  // A record missing in the middle, the list short at the end, and one that is
  // no true impact's.
  const std::vector<ImpactRecord> recorded = {states(1, 0, 10), states(2.5, 0, 99), states(3, 0, 30)};
  const auto paired = records_by_impact(impacts, recorded);
  ASSERT_EQ(paired.size(), 4u);
  EXPECT_EQ(paired[0], &recorded[0]);
  EXPECT_EQ(paired[1], nullptr);
  EXPECT_EQ(paired[2], &recorded[2]);
  EXPECT_EQ(paired[3], nullptr);
  EXPECT_EQ(records_by_impact(impacts, {}), std::vector<const ImpactRecord*>(4, nullptr));
  EXPECT_TRUE(records_by_impact({}, recorded).empty());
}

TEST(RecordsByImpact, BothArmsAtOneInstantPairByArm) {
  const std::vector<TrueImpact> impacts = {impact(1, 0), impact(1, 1)};
  const std::vector<ImpactRecord> recorded = {states(1, 1, 11), states(1, 0, 10)};
  const auto paired = records_by_impact(impacts, recorded);
  ASSERT_EQ(paired.size(), 2u);
  EXPECT_EQ(paired[0], &recorded[1]);
  EXPECT_EQ(paired[1], &recorded[0]);
  // The same arm twice at one instant takes each record once.
  const std::vector<ImpactRecord> one = {states(1, 0, 10)};
  const auto twice = records_by_impact({impact(1, 0), impact(1, 0)}, one);
  EXPECT_EQ(twice[0], &one[0]);
  EXPECT_EQ(twice[1], nullptr);
}

}  // namespace
}  // namespace wiper::runner
