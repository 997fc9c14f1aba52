#pragma once
// The arm motion a plant was really given: every control tick's command, held
// as its quadratic until the next tick (core/control_types.h). Predictions
// made from physics states must move the analytic arms exactly as the physics
// arms were moved; replaying the commands does that for every controller,
// open-loop or not, and keeps the hold's own error (the sinusoid against its
// piecewise quadratic, about A omega^3 tick^3 / 6) out of the comparison.
//
//   CommandLog            the ticks' start times and commands, in time order
//   CommandedMotion       one arm's motion from a log, as an analytic::Motion
//   CommandRecordingPlant a Plant that forwards to another and logs what it is told

#include <memory>
#include <string>
#include <vector>

#include "analytic/motion.h"
#include "plant/plant.h"

namespace wiper::compare {

class CommandLog {
 public:
  // Ticks must come in increasing time (std::logic_error otherwise).
  void add(double t0_s, const ArmCommand& command);
  bool empty() const { return starts_.empty(); }
  std::size_t size() const { return starts_.size(); }
  double first_s() const { return starts_.front(); }
  double last_s() const { return starts_.back(); }
  // The tick in force at t: the last one that starts at or before t (the
  // first tick before the log starts).
  std::size_t tick_at(double t_s) const;
  double start_of(std::size_t tick) const { return starts_[tick]; }
  const ArmCommand& command(std::size_t tick) const { return commands_[tick]; }

 private:
  std::vector<double> starts_;
  std::vector<ArmCommand> commands_;
};

// One arm's intrinsic position (rad) under a log's commands. After the last
// tick the last quadratic goes on.
class CommandedMotion final : public analytic::Motion {
 public:
  CommandedMotion(const CommandLog& log, int arm, double tick_s);
  analytic::MotionSample at(double t_s) const override;
  double sampling_step_s() const override { return tick_s_; }

 private:
  const CommandLog* log_;
  int arm_;
  double tick_s_;
};

class CommandRecordingPlant final : public Plant {
 public:
  CommandRecordingPlant(Plant& plant, CommandLog& log) : plant_(&plant), log_(&log) {}
  PlantConstants nominal_constants() const override { return plant_->nominal_constants(); }
  double time_s() const override { return plant_->time_s(); }
  ArmMeasurement measure_arms() const override { return plant_->measure_arms(); }
  PlantStatus advance(double t_end_s, const ArmCommand& command,
                      std::vector<TrueImpact>& impacts) override;
  std::string lost_reason() const override { return plant_->lost_reason(); }
  PlantSnapshot snapshot() const override { return plant_->snapshot(); }
  const std::vector<ImpactRecord>& impact_records() const override { return plant_->impact_records(); }

 private:
  Plant* plant_;
  CommandLog* log_;
};

}  // namespace wiper::compare
