#include "controllers/wiper_synchroniser.h"

#include <algorithm>
#include <cmath>

namespace wiper::controllers {

namespace {

// Arm measurements older than this are never needed: detections come at most
// a few tolerances and sensor delays after their impact.
constexpr double kHistory_s = 3.0;
// A window fits when the model explains its flights to this fraction of the
// acceptance window. The start-up is lenient (a model with a wrong e still
// starts; a start on a spurious detection is undone by the missed windows that
// follow); a re-synchronisation overrides a running observer, so it needs a
// longer window explained tightly enough that a spurious detection cannot be
// absorbed by the two fitted unknowns.
constexpr double kStartFit = 0.5, kResyncFit = 0.1;

}  // namespace

WiperSynchroniser::WiperSynchroniser(const PlantConstants& constants,
                                     const WiperSyncOptions& options)
    : observer_(constants), options_(options) {
  options_.window = std::max(options_.window, 4);
}

void WiperSynchroniser::queue(const ImpactEvent& event) { queue_.push_back(event); }

void WiperSynchroniser::record_command(const ArmCommand& command) {
  if (history_.empty()) return;
  for (int i = 0; i < kMaxArms; ++i) history_.back().acceleration[i] = command.arms[i].acceleration;
}

void WiperSynchroniser::lose_sync() {
  if (synced_) ++stats_.losses;
  synced_ = false;
  revisable_ = false;
  raw_.clear();
}

void WiperSynchroniser::tick(const ArmMeasurement& arms, std::vector<WiperImpact>& decided) {
  Sample sample;
  sample.t_s = arms.t_s;
  for (int i = 0; i < kMaxArms; ++i) sample.arms[i] = arms.arms[i];
  history_.push_back(sample);
  while (history_.size() > 2 && history_.front().t_s < arms.t_s - kHistory_s) history_.pop_front();
  std::stable_sort(queue_.begin(), queue_.end(),
                   [](const ImpactEvent& a, const ImpactEvent& b) { return a.t_s < b.t_s; });
  for (const ImpactEvent& event : queue_) handle(event, decided);
  queue_.clear();
  close_windows(arms.t_s, decided);
}

WiperImpactInput WiperSynchroniser::arm_at(double t_s, int arm) const {
  WiperImpactInput input{t_s, arm, 0.0, 0.0};
  if (history_.empty()) return input;
  // The first sample at or after t (searched from the newest: impacts are recent).
  size_t j = history_.size();
  while (j > 0 && history_[j - 1].t_s >= t_s) --j;
  if (j == history_.size()) {  // after the newest sample: carry it forward
    const Sample& s = history_.back();
    const double tau = t_s - s.t_s, a = s.acceleration[arm];
    input.mu = s.arms[arm].position + s.arms[arm].velocity * tau + 0.5 * a * tau * tau;
    input.mu_dot = s.arms[arm].velocity + a * tau;
    return input;
  }
  const Sample& s = history_[j];
  const double a = history_[j > 0 ? j - 1 : 0].acceleration[arm];
  const double tau = s.t_s - t_s;  // >= 0: carry the sample back over the tick's quadratic
  input.mu = s.arms[arm].position - s.arms[arm].velocity * tau + 0.5 * a * tau * tau;
  input.mu_dot = s.arms[arm].velocity - a * tau;
  return input;
}

bool WiperSynchroniser::advance(const WiperEstimate& base, const WiperImpactInput& input,
                                WiperImpactKind kind, std::vector<WiperImpact>& decided) {
  WiperImpact impact;
  impact.index = kind == WiperImpactKind::kRevised ? latest_.index : index_ + 1;
  impact.kind = kind;
  impact.estimate = observer_.update(base, input);
  impact.next = observer_.predict(impact.estimate);
  if (kind != WiperImpactKind::kRevised) index_ = impact.index;
  if (!WiperObserver::plausible(impact.estimate) || !impact.next.ok) {
    lose_sync();
    return false;
  }
  base_ = base;
  latest_ = impact;
  decided.push_back(impact);
  return true;
}

void WiperSynchroniser::confirm(std::vector<WiperImpact>& decided) {
  revisable_ = false;
  WiperImpact confirmed = latest_;
  confirmed.kind = WiperImpactKind::kConfirmed;
  decided.push_back(confirmed);
}

void WiperSynchroniser::handle(const ImpactEvent& event, std::vector<WiperImpact>& decided) {
  ++stats_.detections;
  if (!std::isfinite(event.t_s) || event.arm < 0 || event.arm >= kMaxArms) {
    ++stats_.rejected;
    return;
  }
  if (synced_) track(event, decided);
  // Every detection also feeds the raw window: it starts the observer, and
  // re-synchronises it when a longer consistent window disagrees with it.
  if (!push_raw(arm_at(event.t_s, event.arm), !synced_)) return;
  WiperFit fit;
  if (!synced_) {
    if (fit_raw(options_.window, kStartFit, fit)) start(fit, decided);
    return;
  }
  if (!fit_raw(2 * options_.window - 3, kResyncFit, fit)) return;
  const double tol = options_.tolerance_s;
  const WiperFlight next = observer_.predict(fit.estimate);
  const bool same_impact = std::abs(latest_.estimate.t_s - fit.estimate.t_s) <= 1e-9;
  const double disagreement =
      std::abs(latest_.estimate.t_s + latest_.next.time_s - fit.estimate.t_s - next.time_s);
  if (same_impact && disagreement <= 0.5 * tol) return;
  ++stats_.resyncs;
  index_ = fit.estimate.t_s <= latest_.estimate.t_s + tol ? latest_.index : index_ + 1;
  start(fit, decided);
}

void WiperSynchroniser::track(const ImpactEvent& event, std::vector<WiperImpact>& decided) {
  const double tol = options_.tolerance_s;
  // A closer detection of the impact just accepted, while its window is open.
  if (revisable_ && event.arm == latest_.estimate.arm &&
      std::abs(event.t_s - latest_predicted_s_) <
          std::abs(latest_.estimate.t_s - latest_predicted_s_)) {
    ++stats_.revised;
    advance(base_, arm_at(event.t_s, event.arm), WiperImpactKind::kRevised, decided);
    return;
  }
  const double predicted = latest_.estimate.t_s + latest_.next.time_s;  // (7.4)
  const int arm = 1 - latest_.estimate.arm;
  if (event.arm != arm || std::abs(event.t_s - predicted) > tol) {
    ++stats_.rejected;
    return;
  }
  if (revisable_) confirm(decided);  // a flight shorter than the window
  ++stats_.accepted;
  coasted_run_ = 0;
  if (advance(latest_.estimate, arm_at(event.t_s, arm), WiperImpactKind::kMeasured, decided)) {
    revisable_ = true;
    latest_predicted_s_ = predicted;
  }
}

bool WiperSynchroniser::push_raw(const WiperImpactInput& input, bool count) {
  if (!raw_.empty()) {
    const WiperImpactInput& last = raw_.back();
    const double interval = input.t_s - last.t_s;
    if (!(interval > 0.0)) return false;  // out of order or repeated: not a new impact
    const bool plausible = input.arm != last.arm && interval >= options_.min_flight_s &&
                           interval <= options_.max_flight_s;
    if (!plausible) {
      // Something between or around them was missed or spurious: start again
      // from this detection (on the same arm, one impact was probably missed).
      if (count && input.arm == last.arm) ++index_;
      raw_.clear();
    }
  }
  raw_.push_back(input);
  if (count) ++index_;
  if (static_cast<int>(raw_.size()) > 2 * options_.window - 3) raw_.erase(raw_.begin());
  return true;
}

bool WiperSynchroniser::fit_raw(int impacts, double tolerance, WiperFit& fit) const {
  if (static_cast<int>(raw_.size()) < impacts) return false;
  const std::vector<WiperImpactInput> window(raw_.end() - impacts, raw_.end());
  fit = observer_.fit(window);
  return fit.ok && fit.residual_s <= tolerance * options_.tolerance_s;
}

void WiperSynchroniser::start(const WiperFit& fit, std::vector<WiperImpact>& decided) {
  latest_ = {index_, WiperImpactKind::kStarted, fit.estimate, observer_.predict(fit.estimate)};
  synced_ = true;
  revisable_ = false;
  coasted_run_ = 0;
  ++stats_.starts;
  decided.push_back(latest_);
}

void WiperSynchroniser::close_windows(double t_now_s, std::vector<WiperImpact>& decided) {
  const double tol = options_.tolerance_s;
  if (revisable_ && t_now_s > latest_predicted_s_ + tol) confirm(decided);
  // A window that closed empty: the detection was missed; bridge the impact.
  while (synced_) {
    const double predicted = latest_.estimate.t_s + latest_.next.time_s;
    if (!(t_now_s > predicted + tol)) break;
    if (++coasted_run_ > options_.max_coasted) {
      lose_sync();
      break;
    }
    ++stats_.coasted;
    const int arm = 1 - latest_.estimate.arm;
    advance(latest_.estimate, arm_at(predicted, arm), WiperImpactKind::kCoasted, decided);
  }
}

}  // namespace wiper::controllers
