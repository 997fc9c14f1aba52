#pragma once
// Keeps a Wiper controller's observer (7.3) in step with the measured impacts,
// and decides which measured impacts to believe. Shared by wiper_feedback and
// wiper_mirror.
//
//   inputs   measured ImpactEvents (late, spurious or missing ones included);
//            at each control tick the arms' measurement and the command issued
//   outputs  impacts k = 1, 2, ... (the first measured impact is 1), each with
//            the observer's estimate after it and the predicted next flight
//   options  tolerance_s [s]: half-width of the window around each predicted
//            impact; max_coasted: consecutive bridged impacts before restarting;
//            the start-up window (impacts) and its plausible flights [s]
//
// Start-up: alternating detections with plausible intervals form a raw
// window; when its latest `window` (5) detections fit, WiperObserver::fit()
// explaining their flights within tolerance_s/2, the observer starts there.
// Synchronised: a detection on the predicted arm within tolerance_s of the
// predicted time (7.4) is accepted at once (revised if a closer one arrives
// while the window is open, confirmed when it closes); any other detection is
// rejected. A window that closes empty is a missed detection: the impact is
// bridged ("coasted") with the predicted time and the arm's measured motion
// then. More than max_coasted bridges in a row, or an unphysical estimate,
// lose the synchronisation: start-up again. The raw window keeps running:
// when its latest 2 window - 3 (7) detections fit within tolerance_s/10 but
// predict the next impact more than tolerance_s/2 away from the observer (a
// spurious detection was accepted where the real one was missed), the
// observer restarts from the fit ("resync").
//
// The arm's mu, mu_dot at an impact come from its own measurements: the sample
// of the first tick after the impact, carried back with the acceleration
// commanded over that tick (exact for an arm that follows its quadratic).

#include <deque>
#include <vector>

#include "controllers/wiper_observer.h"
#include "core/control_types.h"

namespace wiper::controllers {

struct WiperSyncOptions {
  double tolerance_s = 0.04;
  int max_coasted = 2;
  int window = 5;             // impacts of the start-up fit (>= 4)
  double min_flight_s = 0.1;  // start-up: detections closer than this are not both impacts
  double max_flight_s = 5.0;  // start-up: a longer interval hides missed impacts
};

enum class WiperImpactKind {
  kStarted,   // the last impact of a start-up window that fits: synchronised from here
  kMeasured,   // a detection accepted in its window (tentatively, while the window is open)
  kRevised,    // the same impact again, from a detection closer to the prediction
  kConfirmed,  // the window of a measured impact closed: it stands (same estimate)
  kCoasted,    // no detection in the window: bridged by the prediction
};
// kStarted, kConfirmed and kCoasted are final; kMeasured and kRevised may still
// be revised, so a controller should not yet move the arm that was hit: a
// spurious early detection would otherwise change its motion before the real
// impact.

struct WiperImpact {
  int index = 0;
  WiperImpactKind kind = WiperImpactKind::kMeasured;
  WiperEstimate estimate;  // after this impact
  WiperFlight next;        // predicted flight to impact index + 1 (on the other arm)
};

struct WiperSyncStats {
  int detections = 0, accepted = 0, revised = 0, rejected = 0, coasted = 0;
  int starts = 0, losses = 0, resyncs = 0;
};

class WiperSynchroniser {
 public:
  WiperSynchroniser(const PlantConstants& constants, const WiperSyncOptions& options);

  void queue(const ImpactEvent& event);
  // At a control tick: records the measurement, handles the queued detections
  // and the windows that have closed, and appends the decided impacts in order.
  void tick(const ArmMeasurement& arms, std::vector<WiperImpact>& decided);
  // The command issued at this tick (its accelerations drive the arms until the next).
  void record_command(const ArmCommand& command);
  // Drops the synchronisation (e.g. the controller cannot use the estimate).
  void lose_sync();

  bool synced() const { return synced_; }
  const WiperImpact& latest() const { return latest_; }  // meaningful once synced
  int impact_count() const { return index_; }
  const WiperSyncStats& stats() const { return stats_; }
  const WiperObserver& observer() const { return observer_; }

 private:
  struct Sample {
    double t_s = 0;
    ArmSample arms[kMaxArms];
    double acceleration[kMaxArms] = {0, 0};
  };
  WiperObserver observer_;
  WiperSyncOptions options_;
  std::vector<ImpactEvent> queue_;
  std::deque<Sample> history_;
  std::vector<WiperImpactInput> raw_;  // the latest plausible run of detections
  bool synced_ = false;
  bool revisable_ = false;       // latest_ is a detection whose window is still open
  double latest_predicted_s_ = 0;
  WiperEstimate base_;           // the estimate before latest_ (for revisions)
  WiperImpact latest_;
  int index_ = 0;
  int coasted_run_ = 0;
  WiperSyncStats stats_;

  WiperImpactInput arm_at(double t_s, int arm) const;
  void handle(const ImpactEvent& event, std::vector<WiperImpact>& decided);
  void track(const ImpactEvent& event, std::vector<WiperImpact>& decided);
  // Adds a detection to the raw window (counting it as an impact when `count`);
  // false when it cannot be a new impact.
  bool push_raw(const WiperImpactInput& input, bool count);
  // Fits the latest `impacts` raw detections; true when the largest residual
  // is within `tolerance` times tolerance_s.
  bool fit_raw(int impacts, double tolerance, WiperFit& fit) const;
  void start(const WiperFit& fit, std::vector<WiperImpact>& decided);
  void close_windows(double t_now_s, std::vector<WiperImpact>& decided);
  void confirm(std::vector<WiperImpact>& decided);
  // latest_ <- the impact after `base` described by `input`; false (and the
  // synchronisation lost) when the estimate is unphysical.
  bool advance(const WiperEstimate& base, const WiperImpactInput& input, WiperImpactKind kind,
               std::vector<WiperImpact>& decided);
};

}  // namespace wiper::controllers
