// The progress bar draws in place on standard error, with the time left, and
// ends its line; disabled (stderr not a terminal), it is silent.

#include "report/progress_bar.h"

#include <gtest/gtest.h>

#include <string>

namespace wiper::report {
namespace {

TEST(ProgressBar, FinishDrawsTheFullBarOnOneLine) {
  testing::internal::CaptureStderr();
  {
    ProgressBar bar("render", true);
    for (int i = 1; i <= 40; ++i) bar.update(i / 40.0, std::to_string(i) + "/40 frames");
    bar.finish();
  }
  const std::string text = testing::internal::GetCapturedStderr();
  EXPECT_NE(text.find("\rrender [##############################] 100.0%"), std::string::npos) << text;
  EXPECT_NE(text.find(" left  40/40 frames"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // redrawn with carriage returns, one line in the end
}

TEST(ProgressBar, TheFirstDrawHasNoEstimateYet) {
  testing::internal::CaptureStderr();
  {
    ProgressBar bar("run", true);
    bar.update(0.0);
  }
  const std::string text = testing::internal::GetCapturedStderr();
  EXPECT_NE(text.find("--:-- left"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n') << "the destructor ends the line";
}

TEST(ProgressBar, DisabledIsSilent) {
  testing::internal::CaptureStderr();
  {
    ProgressBar bar("render", false);
    bar.update(0.5, "5/10 frames");
    bar.finish();
  }
  EXPECT_TRUE(testing::internal::GetCapturedStderr().empty());
}

}  // namespace
}  // namespace wiper::report
