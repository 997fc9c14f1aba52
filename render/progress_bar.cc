#include "render/progress_bar.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace wiper::render {

ProgressBar::ProgressBar(std::ostream& out, int total, bool enabled)
    : out_(out), total_(std::max(1, total)), enabled_(enabled), start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressBar::update(int done) {
  done_ = done;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw();
}

void ProgressBar::finish() {
  if (!enabled_) return;
  draw();
  out_ << "\n" << std::flush;
}

void ProgressBar::draw() {
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(static_cast<long>(kWidth) * done_ / total_);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "] %3d%%  %d/%d frames  %.1f frames/s", 100 * done_ / total_, done_, total_,
                seconds > 0 ? done_ / seconds : 0.0);
  std::string line = "\rrender [";
  line.append(static_cast<size_t>(filled), '#').append(static_cast<size_t>(kWidth - filled), '.').append(numbers);
  out_ << line << std::flush;
}

}  // namespace wiper::render
