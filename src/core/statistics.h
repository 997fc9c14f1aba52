#pragma once
// The running mean and spread of a run's steady-state figures (flight times,
// impact positions and phases), and the window they are taken over: the last
// quarter of a run's impacts, where a run that settles has settled.

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace wiper {

struct Moments {
  int n = 0;
  double sum = 0, square = 0;
  void add(double x) {
    ++n;
    sum += x;
    square += x * x;
  }
  double mean() const { return n > 0 ? sum / n : NAN; }
  // The population standard deviation (the spread about the mean of these
  // samples, not an estimate of a wider population's).
  double std() const { return n > 0 ? std::sqrt(std::max(0.0, square / n - mean() * mean())) : NAN; }
};

// The first index of the steady-state window of `count` impacts.
constexpr std::size_t steady_window_start(std::size_t count) { return count - count / 4; }

}  // namespace wiper
