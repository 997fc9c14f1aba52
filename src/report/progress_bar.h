#pragma once
// A one-line progress bar on a terminal: drawn on standard error only when it
// is a TTY (a pipe, a file or CI gets nothing, so outputs stay byte-identical),
// with the elapsed time and an estimate of the time left.

#include <chrono>
#include <cstdio>
#include <string>

namespace wiper::report {

class ProgressBar {
 public:
  // `label` starts the line; `enabled` false makes every call a no-op.
  explicit ProgressBar(std::string label, bool enabled = stderr_is_terminal());
  ~ProgressBar();  // ends the line if anything was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // fraction in [0, 1]; redraws at most ten times a second. `detail` is
  // appended to the line (e.g. "412 impacts").
  void update(double fraction, const std::string& detail = "");
  void finish();

  static bool stderr_is_terminal();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  void draw(double fraction, const std::string& detail);
};

}  // namespace wiper::report
