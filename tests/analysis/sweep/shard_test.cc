// Shards I/N: every cell in exactly one shard, and bad text refused.
#include "analysis/sweep/shard.h"

#include <gtest/gtest.h>

#include "core/parameter_error.h"

namespace wiper::sweep {
namespace {

TEST(Shard, EveryCellInExactlyOneShard) {
  for (int count : {1, 3, 7}) {
    for (int cell = 0; cell < 50; ++cell) {
      int owners = 0;
      for (int i = 1; i <= count; ++i) owners += parse_shard(std::to_string(i) + "/" + std::to_string(count)).contains(cell);
      EXPECT_EQ(owners, 1) << cell << " of " << count;
    }
  }
  EXPECT_TRUE(parse_shard("2/4").contains(5));
  EXPECT_EQ(parse_shard("2/4").text(), "2/4");
  EXPECT_TRUE(parse_shard("1/1").whole());
}

TEST(Shard, RefusesWhatIsNotIOfN) {
  for (const char* text : {"0/4", "5/4", "1/0", "a/b", "1", "1/2/3", "-1/2", "/2", "1/"})
    EXPECT_THROW(parse_shard(text), ParameterError) << text;
}

}  // namespace
}  // namespace wiper::sweep
