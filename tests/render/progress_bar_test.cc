// The progress bar draws in place and ends its line; disabled, it is silent.

#include <gtest/gtest.h>

#include <sstream>

#include "render/progress_bar.h"

namespace wiper::render {
namespace {

TEST(ProgressBar, FinishDrawsTheFullBarOnOneLine) {
  std::ostringstream out;
  ProgressBar bar(out, 40, true);
  for (int i = 1; i <= 40; ++i) bar.update(i);
  bar.finish();
  const std::string text = out.str();
  EXPECT_NE(text.find("render [##############################] 100%  40/40 frames"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // redrawn with carriage returns, one line in the end
}

TEST(ProgressBar, DisabledIsSilent) {
  std::ostringstream out;
  ProgressBar bar(out, 10, false);
  bar.update(5);
  bar.finish();
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace wiper::render
