#pragma once
// Prescribed actuator motions: the position of a 1D paddle s(t) [m], or the
// intrinsic rotation of an edge mu(t) [rad] (positive closes the wedge, see
// docs/theory-notes.md, "Conventions"). Models ask a motion for its value and
// first two derivatives; root finders also need the longest time step over which
// the motion is smooth enough to be sampled without missing a crossing.

#include <memory>

namespace wiper::analytic {

struct MotionSample {
  double position = 0;      // s [m] or mu [rad]
  double velocity = 0;      // per second
  double acceleration = 0;  // per second squared
};

class Motion {
 public:
  virtual ~Motion() = default;
  virtual MotionSample at(double t_s) const = 0;
  // A time step short enough that the motion is close to quadratic over it; the
  // event finders sample the gap function at this step (or finer).
  virtual double sampling_step_s() const = 0;
};

// offset + amplitude * sin(omega t + phase): (3.7) for the paddle, (6.62) for the
// edges (with offset = -amplitude sin(phase of impact) so that mu* = 0).
class SinusoidalMotion final : public Motion {
 public:
  SinusoidalMotion(double amplitude, double omega_radps, double phase_rad = 0.0,
                   double offset = 0.0);
  MotionSample at(double t_s) const override;
  double sampling_step_s() const override;
  double amplitude() const { return amplitude_; }
  double omega_radps() const { return omega_; }
  double phase_rad() const { return phase_; }
  double offset() const { return offset_; }

 private:
  double amplitude_, omega_, phase_, offset_;
};

// A motion that stays at `position` (an unactuated edge or paddle).
class FixedMotion final : public Motion {
 public:
  explicit FixedMotion(double position = 0.0) : position_(position) {}
  MotionSample at(double) const override { return {position_, 0.0, 0.0}; }
  double sampling_step_s() const override;

 private:
  double position_;
};

// position = rate * t: an edge pushed at constant speed. Under the map B only
// the speed at impact matters, so this realises (6.24)'s prescribed edge speeds.
class ConstantRateMotion final : public Motion {
 public:
  explicit ConstantRateMotion(double rate) : rate_(rate) {}
  MotionSample at(double t_s) const override { return {rate_ * t_s, rate_, 0.0}; }
  double sampling_step_s() const override;

 private:
  double rate_;
};

// The quadratic an ideal arm follows between two control ticks:
// position + velocity (t - t0) + acceleration (t - t0)^2 / 2.
class QuadraticMotion final : public Motion {
 public:
  QuadraticMotion(double t0_s, double position, double velocity, double acceleration)
      : t0_(t0_s), position_(position), velocity_(velocity), acceleration_(acceleration) {}
  MotionSample at(double t_s) const override;
  double sampling_step_s() const override;

 private:
  double t0_, position_, velocity_, acceleration_;
};

}  // namespace wiper::analytic
