#include "analysis/compare/commanded_motion.h"

#include <algorithm>
#include <stdexcept>

namespace wiper::compare {

void CommandLog::add(double t0_s, const ArmCommand& command) {
  if (!starts_.empty() && !(t0_s > starts_.back()))
    throw std::logic_error("command ticks must come in increasing time");
  starts_.push_back(t0_s);
  commands_.push_back(command);
}

std::size_t CommandLog::tick_at(double t_s) const {
  const auto after = std::upper_bound(starts_.begin(), starts_.end(), t_s);
  return after == starts_.begin() ? 0 : static_cast<std::size_t>(after - starts_.begin()) - 1;
}

CommandedMotion::CommandedMotion(const CommandLog& log, int arm, double tick_s)
    : log_(&log), arm_(arm), tick_s_(tick_s) {
  if (log.empty()) throw std::logic_error("a commanded motion needs at least one command");
}

analytic::MotionSample CommandedMotion::at(double t_s) const {
  const std::size_t tick = log_->tick_at(t_s);
  const ArmSetpoint& s = log_->command(tick).arms[static_cast<std::size_t>(arm_)];
  const double tau = t_s - log_->start_of(tick);
  // The same quadratic the plant's arms follow (physics/refining_world.h).
  return {s.position + s.velocity * tau + s.acceleration * tau * tau / 2,
          s.velocity + s.acceleration * tau, s.acceleration};
}

PlantStatus CommandRecordingPlant::advance(double t_end_s, const ArmCommand& command,
                                           std::vector<TrueImpact>& impacts) {
  log_->add(plant_->time_s(), command);
  return plant_->advance(t_end_s, command, impacts);
}

}  // namespace wiper::compare
