#pragma once
// A Plant that wraps the plant of a run and records it without the closed loop
// knowing: frames (snapshots at the first tick at or after each frame instant,
// docs/recording.md), the same commands forwarded to a shadow plant for the
// ghost, and the run's progress. The controller still sees only the wrapped
// plant's measurements.

#include <functional>
#include <optional>
#include <vector>

#include "plant/plant.h"

namespace wiper::runner {

struct RecordingOptions {
  double frame_period_s = 0;  // 0: no frames
  Plant* shadow = nullptr;    // driven by the same commands; its snapshot is the ghost
  // Called after each advance with the plant's time and the true impacts so far.
  std::function<void(double t_s, std::size_t impacts)> progress;
};

class RecordingPlant final : public Plant {
 public:
  RecordingPlant(Plant& plant, RecordingOptions options);
  PlantConstants nominal_constants() const override { return plant_.nominal_constants(); }
  double time_s() const override { return plant_.time_s(); }
  ArmMeasurement measure_arms() const override { return plant_.measure_arms(); }
  PlantStatus advance(double t_end_s, const ArmCommand& command, std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return plant_.lost_reason(); }
  PlantSnapshot snapshot() const override { return plant_.snapshot(); }
  const std::vector<ImpactRecord>& impact_records() const override { return plant_.impact_records(); }

  // Records the final state as the last frame (unless it already is).
  void finish();
  const std::vector<PlantSnapshot>& frames() const { return frames_; }
  const std::vector<std::optional<PlantSnapshot>>& ghost() const { return ghost_; }

 private:
  Plant& plant_;
  RecordingOptions options_;
  double t0_s_;
  long next_frame_ = 0;
  std::size_t impacts_ = 0;
  bool shadow_lost_ = false;
  std::vector<TrueImpact> shadow_impacts_;
  std::vector<PlantSnapshot> frames_;
  std::vector<std::optional<PlantSnapshot>> ghost_;
  void record();
};

}  // namespace wiper::runner
