#pragma once
// The observer of the Wiper controllers: the controller's own copy of Wiper's
// model on the rotational map (7.2), synchronised with the puck by the measured
// impact times (7.3). It never sees the puck: only impact times, the hit arm,
// and that arm's measured angle and rate at the impact.
//
//   inputs     per impact: its measured time t[k], the arm, and the arm's
//              measured mu[k], mu_dot[k] (intrinsic, rad and rad/s)
//   state      the estimate after impact k: (Vr, Vn, R), scaled (Vr = v_r/cos
//              theta, Vn = v_n/sin theta > 0 leaving the arm, R = r/cos theta)
//   outputs    the predicted flight from an estimate: the next impact time
//              t_u[k+1] (7.4), the incoming normal speed |Vn^-|[k+1] (6.2) and
//              the impact radius R_u[k+1] (7.7)
//   constants  the ESTIMATED e, g, theta of PlantConstants
//
// (7.3) recomputes R[k] from Vn[k-1] and the measured flight, and the
// velocities from the measured flight: the estimate's error contracts by about
// 0.89 per impact at Chapter 7's operating point (tests/run/wiper_observer_test.cc),
// so a start-up fit gives it its first state: fit() solves, by Gauss-Newton, for
// the (Vr, Vn) after the first impact of a window whose later flight times
// (6.5), propagated with (7.3), match the measured ones (three flights for two
// unknowns: the spare one checks the window's consistency).

#include <vector>

#include "core/control_types.h"

namespace wiper::controllers {

struct WiperEstimate {
  double t_s = 0;  // the impact's measured (or bridged) time
  int arm = 0;     // 0 right, 1 left
  double Vr = 0, Vn = 0, R = 0;
};

// The flight from an estimate in the fixed wedge, (6.2), (6.5), (7.7).
struct WiperFlight {
  bool ok = false;        // false: no flight to the other arm (stuck, below the vertex, same arm)
  double time_s = 0;      // Delta t (6.5): t_u[k+1] = t[k] + time_s (7.4)
  double Vn_before = 0;   // |Vn^-|[k+1] (6.2)
  double Vr_before = 0;   // Vr^-[k+1] (6.2)
  double R_next = 0;      // R_u[k+1] (7.7)
};

// What the observer is told about one impact.
struct WiperImpactInput {
  double t_s = 0;
  int arm = 0;
  double mu = 0, mu_dot = 0;  // the hit arm's measured angle and rate then
};

struct WiperFit {
  bool ok = false;
  WiperEstimate estimate;    // after the window's last impact
  double residual_s = 0;     // the largest |predicted - measured| flight time
};

class WiperObserver {
 public:
  explicit WiperObserver(const PlantConstants& constants);

  // (6.2), (6.5), (7.4), (7.7).
  WiperFlight predict(const WiperEstimate& after) const;
  // (7.3): the estimate after the next impact, on the other arm, from the
  // estimate after the previous one and the next impact's measurements.
  WiperEstimate update(const WiperEstimate& previous, const WiperImpactInput& next) const;
  // The start-up fit over a window of alternating impacts (at least 4; 5 and
  // more leave a spare flight to check). Not ok when it does not converge or
  // gives an unphysical state.
  WiperFit fit(const std::vector<WiperImpactInput>& window) const;
  // A finite estimate with the puck leaving the arm (Vn > 0) above the vertex.
  static bool plausible(const WiperEstimate& estimate);

  double alpha() const { return alpha_; }
  const PlantConstants& constants() const { return constants_; }

 private:
  PlantConstants constants_;
  double alpha_, a2_;
  // Propagates (Vr, Vn) after window[0] through the window; appends the
  // flight-time residuals of window[2..] and returns the estimate at the end.
  WiperEstimate propagate(double Vr, double Vn, const std::vector<WiperImpactInput>& window,
                          std::vector<double>& residuals) const;
};

}  // namespace wiper::controllers
