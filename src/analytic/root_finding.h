#pragma once
// Root finding for event detection: Brent's method on a bracket, and the search
// for the first zero crossing of a gap function (the signed distance between a
// body and a surface, positive while apart).

#include <functional>

namespace wiper::analytic {

// Finds x in [a, b] with f(x) = 0, given f(a) and f(b) of opposite signs (or
// one of them zero). Converges to |b - a| <= x_tolerance. Brent (1973): inverse
// quadratic interpolation with bisection as a safeguard, so it never needs more
// than about (log2 of the bracket / tolerance)^2 evaluations.
double brent_root(const std::function<double(double)>& f, double a, double b, double fa,
                  double fb, double x_tolerance);

// A gap function h(t) and its time derivative.
struct GapSample {
  double gap = 0;
  double rate = 0;
};
using GapFunction = std::function<GapSample(double)>;

enum class CrossingStatus {
  kFound,     // h crosses zero from above at `time`
  kGrazing,   // h touches zero tangentially (|h| below the tolerance at a minimum)
  kSticking,  // at the start h = 0 and h does not become positive: no flight
  kNone,      // no crossing before the horizon
};

struct Crossing {
  CrossingStatus status = CrossingStatus::kNone;
  double time = 0;
};

struct CrossingSearch {
  double step_s = 1e-3;            // sampling step: at most one extremum of h per step
  double horizon_s = 10.0;         // give up after this long
  double time_tolerance_s = 1e-13; // Brent's tolerance on the crossing instant
  double gap_tolerance = 1e-12;    // |h| below this at a minimum is a graze
};

// Searches (t0, t0 + horizon] for the first instant where h falls to zero.
// h(t0) >= 0 is expected; h(t0) = 0 is the instant just after an impact on this
// very surface, where h must then grow (else kSticking). Within each step the
// sign of h at the ends and of h' at the ends reveal a hidden double crossing:
// a minimum is located by Brent on h' and checked for a negative gap.
Crossing first_crossing(const GapFunction& h, double t0, const CrossingSearch& search);

}  // namespace wiper::analytic
