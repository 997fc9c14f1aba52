#pragma once
// Root finding for event detection: Brent's method on a bracket, and the search
// for the first zero crossing of a gap function (the signed distance between a
// body and a surface, positive while apart).

#include <functional>
#include <vector>

namespace wiper::analytic {

// Finds x in [a, b] with f(x) = 0, given f(a) and f(b) of opposite signs (or
// one of them zero). Converges to |b - a| <= x_tolerance. Brent (1973): inverse
// quadratic interpolation with bisection as a safeguard, so it never needs more
// than about (log2 of the bracket / tolerance)^2 evaluations.
double brent_root(const std::function<double(double)>& f, double a, double b, double fa,
                  double fb, double x_tolerance);

// Every root of f on [lo, hi], found by sampling f at samples + 1 equally
// spaced points (only the interior ones when `open_ends`, for an f undefined at
// the ends) and running Brent on each sign change. A pair of roots between two
// samples (f dips through zero and back: a fold) is found too: where |f| has a
// local minimum at a sample without a sign change, the minimum is located by
// golden section and, if f changes sign there, both roots are bracketed by it.
// f must be finite and continuous except for jumps larger than `jump_limit`
// (the wrap of an angle at +-pi), which are not roots. A function defined only
// on part of the interval must be continued across the edge of its domain
// before it comes here (a NaN would hide a root within one sample of the
// edge); the caller then checks each root against the domain. Roots increase.
std::vector<double> sampled_roots(const std::function<double(double)>& f, double lo, double hi,
                                  int samples, double jump_limit, double x_tolerance,
                                  bool open_ends = true);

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
