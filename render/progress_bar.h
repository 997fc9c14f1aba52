#pragma once
// A one-line progress bar ("render [#####.....]  50%  900/1801 frames  61 frames/s"),
// redrawn in place with a carriage return at most ten times a second.

#include <chrono>
#include <ostream>

namespace wiper::render {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, int total, bool enabled);
  void update(int done);
  // Draws the final state and ends the line.
  void finish();

 private:
  std::ostream& out_;
  int total_;
  bool enabled_;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  void draw();
};

}  // namespace wiper::render
