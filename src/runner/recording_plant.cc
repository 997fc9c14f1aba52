#include "runner/recording_plant.h"

#include <cmath>

namespace wiper::runner {

RecordingPlant::RecordingPlant(Plant& plant, RecordingOptions options)
    : plant_(plant), options_(std::move(options)), t0_s_(plant.time_s()) {
  if (options_.frame_period_s > 0) record();
}

void RecordingPlant::record() {
  frames_.push_back(plant_.snapshot());
  if (options_.shadow && !shadow_lost_) {
    ghost_.push_back(options_.shadow->snapshot());
  } else {
    ghost_.push_back(std::nullopt);
  }
  ++next_frame_;
}

PlantStatus RecordingPlant::advance(double t_end_s, const ArmCommand& command,
                                    std::vector<TrueImpact>& impacts) {
  const std::size_t before = impacts.size();
  const PlantStatus status = plant_.advance(t_end_s, command, impacts);
  impacts_ += impacts.size() - before;
  if (options_.shadow && !shadow_lost_) {
    shadow_impacts_.clear();
    // A shadow that loses its object stops; the run goes on without a ghost.
    shadow_lost_ = options_.shadow->advance(t_end_s, command, shadow_impacts_) == PlantStatus::kLost;
  }
  if (options_.frame_period_s > 0) {
    // Frame i is due at t0 + i T (counted, not accumulated); one tick records
    // at most one frame, and frames a long tick jumps over are skipped.
    const double due = t0_s_ + static_cast<double>(next_frame_) * options_.frame_period_s;
    if (plant_.time_s() >= due - 1e-9 * options_.frame_period_s) {
      record();
      while (t0_s_ + static_cast<double>(next_frame_) * options_.frame_period_s <= plant_.time_s()) ++next_frame_;
    }
  }
  if (options_.progress) options_.progress(plant_.time_s(), impacts_);
  return status;
}

void RecordingPlant::finish() {
  if (options_.frame_period_s <= 0) return;
  if (frames_.empty() || frames_.back().t_s < plant_.time_s()) record();
}

}  // namespace wiper::runner
