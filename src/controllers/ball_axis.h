#pragma once
// One blind ball axis: an arm juggling a ball that flies ballistically along the
// arm's normal under gravity g (the 1D ball of Chapter 4; each edge of the
// square wedge, Section 7.2). It sees only the measured impact times and its
// own arm's measured motion; its internal model is the observer (4.14).
//
//   inputs   measured impact times (queue_impact), the arm's measurement at
//            each tick (on_tick)
//   outputs  the arm's setpoint at each tick (before clamping; the caller clamps
//            and reports what it sent with sent())
//
// Laws (the plan made after each impact, re-initialised at each impact):
//   kDeadbeat          (4.15): t_u (4.5), s_dot_u (4.6), the quadratic (4.7),
//                      v_rho and s_rho from the schedule
//   kDeadbeatIntegral  (4.15) with v_rho from the reference impact times
//                      (4.25)-(4.26): the phase (integral) form
//   kBlindMirror       (4.16): s = (-(1-e)/(1+e) - kappa1 (E_rho - E_hat)) beta_hat,
//                      mirrored about s_rho (the thesis's s_rho = 0)
//
// Modes and faults:
//   acquiring  before the observer has two consistent impacts (and after a
//              fault): BallFallback, the open-loop sinusoid (3.7) at the
//              reference flight time, with a toss when no impact comes for two
//              flights; every measured impact is taken, and two
//              consecutive ones whose flight is consistent (consistent_flight)
//              start tracking
//   tracking   an impact is accepted only inside the window
//              |t - t_u| <= window (t_u - t[k]) around the predicted time t_u
//              and if its flight is consistent; others are rejected (false or
//              late detections), unless one lies less than half as far from
//              the previous prediction as the impact accepted for it, which
//              it then supersedes (a false detection just before the true
//              one). With no accepted impact by t_u + window, the impact is
//              assumed to have happened as planned (a missed detection): a
//              virtual impact at t_u with the arm's measured position and the
//              planned velocity; the next measured impact confirms it only if
//              its flight (3.4) left with that velocity (to 30 %). Three
//              rejections or three virtual impacts in a row are a fault:
//              back to acquiring.
//   A new plan never starts above the ball (theory notes): it is taken only once
//   it lies 1 mm below a cautious ball estimate (the impact's arm rate plus a
//   quarter of the estimated separation speed: v_hat may be 4 times too
//   large), or below beta_hat itself past the time their gap is largest. Until then the arm
//   follows the lower of its previous trajectory and its own free fall from the
//   impact, s[k] + s_dot[k] (t - t[k]) - g/2 (t - t[k])^2, which the ball (it
//   left the arm faster than s_dot[k]) never meets.
//
// Impacts are numbered from 1, the first measured one (Proposition 1); the
// number indexes the reference schedule. In the integral form the number is the
// reference slot of the clock, which may skip a slot to stay in phase.

#include <string>

#include "controllers/ball_fallback.h"
#include "controllers/ball_observer.h"
#include "controllers/reference.h"

namespace wiper::controllers {

enum class BallLaw { kDeadbeat, kDeadbeatIntegral, kBlindMirror };

struct BallAxisSettings {
  BallLaw law = BallLaw::kDeadbeat;
  double gamma_mps2 = 0;     // (4.7)'s acceleration when gamma_symbol is empty
  std::string gamma_symbol;  // "gamma_stat" (4.20) or "gamma_dyn" (4.21), from the estimated e
  double kappa1 = 0.025;     // (4.16) [s^2/m^2]
  double noise_level = 0;    // eps_nl of (4.24)
  std::uint64_t noise_seed = 1;
  double window = 0.4;       // acceptance window, fraction of the predicted flight
  double phase_fraction = 0; // integral form: this axis lags the clock by f T (7.1)
};

struct BallAxisStatus {
  bool tracking = false;
  int impact_number = 0;       // the number of the last impact (measured or virtual)
  int accepted = 0, rejected = 0, virtual_impacts = 0, faults = 0;
  int superseded = 0;              // accepted impacts replaced by a later, nearer one
  int tosses = 0;                  // fallback tosses of a ball that may rest on the arm
  double predicted_impact_s = 0;   // t_u of the current plan (tracking)
  double velocity_estimate = 0;    // v_hat of the last impact
  double gamma_mps2 = 0;           // the resolved acceleration
};

struct AxisConstants {
  double g_mps2 = 9.81;      // gravity along the axis
  double restitution = 0.7;  // estimated e
  double arm_min = -0.5, arm_max = 0.5;
};

class BallAxis {
 public:
  // `clock` (integral form only) may be shared by several axes; not owned.
  BallAxis(BallAxisSettings settings, ReferenceSchedule schedule, ReferenceClock* clock);
  void reset(const AxisConstants& constants, double t0_s);
  void queue_impact(double t_s);  // a non-finite time is rejected at once
  ArmSetpoint on_tick(double t_s, const ArmSample& measured);
  void sent(const ArmSetpoint& setpoint) { last_acceleration_ = setpoint.acceleration; }
  const BallAxisStatus& status() const { return status_; }

 private:
  struct Plan {
    Quadratic path;            // the arm's trajectory until the next impact
    double t_u = 0;            // predicted impact time
    double v_after = 0;        // predicted post-impact velocity
    int slot = 0;              // the number of the predicted impact
    double window_s = 0;
  };

  BallAxisSettings settings_;
  ReferenceSchedule schedule_;
  ReferenceClock* clock_;
  AxisConstants k_;
  double gamma_ = 0;
  ArmTrace trace_;
  ObserverNoise noise_;
  std::vector<double> queued_;
  double last_acceleration_ = 0;
  BallAxisStatus status_;

  bool tracking_ = false;
  bool have_last_ = false;
  BallImpact last_;           // last accepted (or virtual) impact
  Plan plan_;
  BallFallback fallback_;
  // The impact before last_ and the plan that predicted last_: a later
  // detection nearer that prediction supersedes a false one accepted first.
  bool have_prior_ = false, last_measured_ = false;
  BallImpact prior_;
  Plan prior_plan_;
  double assumed_velocity_ = 0;  // the post-impact velocity assumed at a virtual impact
  // The guard against starting above the ball.
  bool pending_ = false;
  bool previous_is_fallback_ = false;
  Quadratic previous_, ball_, cautious_, safe_;
  double pending_deadline_s_ = 0;
  int rejections_in_row_ = 0, virtual_in_row_ = 0;

  void handle(double t_event, double t_now);
  void acquire(const BallImpact& impact, double t_now);
  void track(const BallImpact& impact, double t_now);
  bool supersedes(const BallImpact& impact) const;
  bool confirms_assumed(const BallImpact& impact) const;
  void reject(double t_now);
  void virtual_impact(double t_now);
  void start_tracking(const BallImpact& impact, double v_hat, double t_now);
  void enter_fallback(double t_now);
  bool make_plan(const BallImpact& impact, double v_hat, Plan& plan) const;
  bool plan_deadbeat(const BallImpact& impact, double v_hat, Plan& plan) const;
  bool plan_mirror(const BallImpact& impact, double v_hat, Plan& plan) const;
  void install(const Plan& plan, const BallImpact& impact, double v_hat, double t_now);
  ArmSetpoint command(double t_s);
  int next_slot(double t_s);  // may anchor the clock
  double reference_flight(int slot) const;
};

}  // namespace wiper::controllers
