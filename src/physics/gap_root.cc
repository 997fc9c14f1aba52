#include "physics/gap_root.h"

#include <algorithm>
#include <cmath>

namespace wiper::physics {

namespace {
double gap_at(double c0, double c1, double c2, double tau) { return c0 + tau * (c1 + tau * c2); }

// Bisection: the guard for a root the closed form puts just outside the
// bracket by rounding.
double bisect(double c0, double c1, double c2, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (gap_at(c0, c1, c2, mid) > 0 ? lo : hi) = mid;
  }
  return hi;
}
}  // namespace

double closing_root(double c0, double c1, double c2, double tau_lo, double tau_hi) {
  if (!(gap_at(c0, c1, c2, tau_lo) > 0)) return tau_lo;
  if (gap_at(c0, c1, c2, tau_hi) > 0) return tau_hi;
  double roots[2] = {NAN, NAN};
  if (c2 == 0.0) {
    if (c1 != 0.0) roots[0] = -c0 / c1;
  } else {
    const double discriminant = c1 * c1 - 4.0 * c2 * c0;
    if (discriminant >= 0.0) {
      // The stable pair of formulas: no cancellation between c1 and the root.
      const double q = -0.5 * (c1 + std::copysign(std::sqrt(discriminant), c1));
      roots[0] = q / c2;
      if (q != 0.0) roots[1] = c0 / q;
    }
  }
  // The gap changes sign once in the bracket: the root inside it is the one.
  for (double tau : roots)
    if (tau >= tau_lo && tau <= tau_hi) return tau;
  return bisect(c0, c1, c2, tau_lo, tau_hi);
}

}  // namespace wiper::physics
