#include "analytic/root_finding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace wiper::analytic {

double brent_root(const std::function<double(double)>& f, double a, double b, double fa,
                  double fb, double x_tolerance) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0) == (fc > 0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tolerance =
        2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * x_tolerance;
    const double half_width = 0.5 * (c - b);
    if (std::abs(half_width) <= tolerance || fb == 0.0) return b;
    if (std::abs(e) >= tolerance && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {  // secant step
        p = 2.0 * half_width * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * half_width * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * half_width * q - std::abs(tolerance * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = half_width;
        e = d;
      }
    } else {
      d = half_width;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tolerance ? d : (half_width > 0 ? tolerance : -tolerance);
    fb = f(b);
  }
  return b;
}

namespace {

// The minimum of |f| on [a, b] by golden section (f of one sign at a and b).
double golden_minimum_of_modulus(const std::function<double(double)>& f, double a, double b,
                                 double x_tolerance) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = std::abs(f(c)), fd = std::abs(f(d));
  for (int i = 0; i < 200 && b - a > x_tolerance; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = std::abs(f(c));
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = std::abs(f(d));
    }
  }
  return 0.5 * (a + b);
}

bool continuous_between(double fa, double fb, double jump_limit) {
  return std::isfinite(fa) && std::isfinite(fb) && std::abs(fa - fb) < jump_limit;
}

}  // namespace

std::vector<double> sampled_roots(const std::function<double(double)>& f, double lo, double hi,
                                  int samples, double jump_limit, double x_tolerance,
                                  bool open_ends) {
  std::vector<double> roots;
  const int first = open_ends ? 1 : 0, last = open_ends ? samples - 1 : samples;
  double x0 = NAN, f0 = NAN, x1 = NAN, f1 = NAN;  // the two previous samples
  for (int i = first; i <= last; ++i) {
    const double x = i == samples ? hi : lo + (hi - lo) * i / samples;
    const double value = f(x);
    if (value == 0.0) {
      roots.push_back(x);
    } else if (continuous_between(f1, value, jump_limit) && f1 != 0.0 &&
               (f1 < 0) != (value < 0)) {
      roots.push_back(brent_root(f, x1, x, f1, value, x_tolerance));
    } else if (continuous_between(f0, f1, jump_limit) && continuous_between(f1, value, jump_limit) &&
               (f0 < 0) == (f1 < 0) && (f1 < 0) == (value < 0) && f0 != 0.0 &&
               std::abs(f1) < std::abs(f0) && std::abs(f1) < std::abs(value)) {
      // A dip toward zero at x1: two roots may hide between x0 and x.
      const double xm = golden_minimum_of_modulus(f, x0, x, x_tolerance);
      const double fm = f(xm);
      if (fm == 0.0) {
        roots.push_back(xm);
      } else if ((fm < 0) != (f1 < 0)) {
        roots.push_back(brent_root(f, x0, xm, f0, fm, x_tolerance));
        roots.push_back(brent_root(f, xm, x, fm, value, x_tolerance));
      }
    }
    x0 = x1;
    f0 = f1;
    x1 = x;
    f1 = value;
  }
  return roots;
}

namespace {

// The extremum of h inside [a, b], where h' changes sign.
double extremum_time(const GapFunction& h, double a, double b, double rate_a, double rate_b,
                     double tolerance) {
  return brent_root([&](double t) { return h(t).rate; }, a, b, rate_a, rate_b, tolerance);
}

}  // namespace

Crossing first_crossing(const GapFunction& h, double t0, const CrossingSearch& search) {
  const auto gap_at = [&](double t) { return h(t).gap; };
  const double t_end = t0 + search.horizon_s;
  double a = t0;
  GapSample sa = h(a);
  // Just after an impact on this surface: the gap must open.
  if (sa.gap <= search.gap_tolerance && sa.rate <= 0.0) {
    const GapSample later = h(a + std::min(search.step_s, search.horizon_s) * 1e-3);
    if (later.gap <= 0.0) return {CrossingStatus::kSticking, t0};
  }
  while (a < t_end) {
    const double b = std::min(a + search.step_s, t_end);
    const GapSample sb = h(b);
    const bool starts_closed = sa.gap <= 0.0;  // only possible at t0
    if (sb.gap <= 0.0 && !starts_closed) {
      return {CrossingStatus::kFound,
              brent_root(gap_at, a, b, sa.gap, sb.gap, search.time_tolerance_s)};
    }
    if (sb.gap <= 0.0 && starts_closed) {
      // Opened and closed again within one step: split at the maximum.
      if (sa.rate > 0.0 && sb.rate < 0.0) {
        const double tm = extremum_time(h, a, b, sa.rate, sb.rate, search.time_tolerance_s);
        const double gm = gap_at(tm);
        if (gm > 0.0) {
          return {CrossingStatus::kFound,
                  brent_root(gap_at, tm, b, gm, sb.gap, search.time_tolerance_s)};
        }
      }
      return {CrossingStatus::kSticking, t0};
    }
    if (sa.rate < 0.0 && sb.rate > 0.0) {
      // A minimum inside the step: it may dip below zero and come back.
      const double tm = extremum_time(h, a, b, sa.rate, sb.rate, search.time_tolerance_s);
      const double gm = gap_at(tm);
      if (gm < -search.gap_tolerance && !starts_closed) {
        return {CrossingStatus::kFound,
                brent_root(gap_at, a, tm, sa.gap, gm, search.time_tolerance_s)};
      }
      if (std::abs(gm) <= search.gap_tolerance) return {CrossingStatus::kGrazing, tm};
    }
    a = b;
    sa = sb;
  }
  return {CrossingStatus::kNone, t_end};
}

}  // namespace wiper::analytic
