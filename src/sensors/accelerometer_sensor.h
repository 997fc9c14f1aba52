#pragma once
// An accelerometer-like impact sensor: it detects an impact from the arm's own
// angular acceleration, which exists because the arm has finite mass (a puck's
// impulse J at distance r changes the arm's rate by r J / I within one step,
// while the servo can only accelerate it by its torque limit over I). It is fed
// the arm's rate once per physics step (or an acceleration), high-passes the
// acceleration (the sinusoid's own A omega^2 must not count) and reports an
// impact when |high-pass| crosses a threshold, then ignores that arm for a
// refractory period (the servo's recovery and contact chatter follow an
// impact). Like ImpactSensorModel: latency, uniform jitter, missed and
// spurious (Poisson) detections, every draw from the model's seed.
//
// Two ways to tell the impact from the arm's own motion:
//   - sample_rate(t, arm, rate, drive_acceleration): the caller knows what the
//     motor and the arm's weight alone did over the step (a torque-driven
//     arm: physics::ArmStepTap); the residual, measured minus drive, is the
//     contacts' kick alone, zero for any commanded motion, so the threshold
//     can sit just under the kick of the slowest impact of interest
//     (impact_threshold_radps2);
//   - sample_rate(t, arm, rate): a 10 ms high-pass stands in for the drive;
//     the servo's own corrections then pass it, and the threshold must stay
//     above them (the default 60 rad/s^2 hears impacts above about 0.5 m/s).
//
// As a Sensor (sensor.h), it is given an ArmMotionFeed and reads the samples
// of each advance from it in observe(); the true impacts it is shown there only
// name, for the record, the impact each crossing reports (the first one on
// that arm at most kAttributionWindow_s before it, not yet reported): they
// never change what it detects.
//
//   inputs   sample_rate(t, arm, rate[, drive]) per arm per physics step, or
//            a feed read in observe()
//   outputs  collect(t, ready): ImpactEvents time-stamped at the detecting
//            sample plus latency and jitter, in time order

#include <array>
#include <cstdint>
#include <vector>

#include "core/control_types.h"
#include "sensors/detections.h"
#include "sensors/sensor.h"

namespace wiper::sensors {

// The smallest impact a detector must hear, and the arm it hits.
struct SmallestImpact {
  double speed_mps = 0.05;             // normal approach speed
  double distance_m = 0.3;             // from the pivot (the lever of the kick)
  double puck_mass_kg = 0.05;
  double arm_pivot_inertia_kgm2 = 0.48;  // physics::PhysicsModel::arm_pivot_inertia_kgm2()
  double restitution = 0.7;
  double step_s = 1e-3;                // the rate's sampling step
};
// The arm's rate jump from that impact (two-body law: the arm is a mass
// M = I / r^2 at the contact, the puck leaves with (1 + e) m M / (m + M) v of
// impulse), over one step, halved: a residual threshold with a factor two of
// margin below the slowest kick of interest.
double impact_threshold_radps2(const SmallestImpact& impact);

struct AccelerometerSensorModel {
  // |residual angular acceleration| that counts as an impact. The default
  // suits the high-pass: above the servo's own corrections (5 N m over the
  // 0.12 kg m^2 of a 0.6 m, 1 kg arm: under 50 rad/s^2) and below the kick of
  // a 0.5 m/s impact at the orbit's distance. With the drive acceleration,
  // take impact_threshold_radps2 instead.
  double threshold_radps2 = 60.0;
  double high_pass_time_constant_s = 0.01;  // removes the commanded motion's acceleration
  double refractory_s = 0.1;                // per arm, from each crossing (reported or not)
  double latency_s = 0;                     // every detection is this late
  double jitter_s = 0;                      // plus a uniform draw in [0, jitter]
  double miss_probability = 0;              // a crossing goes unreported
  double false_rate_hz = 0;                 // spurious detections (Poisson), on a random arm
  // The accelerometer's own noise: a uniform draw in [-noise, noise] added to
  // each measured acceleration (from a stream of its own, so that a noiseless
  // sensor draws exactly as before).
  double noise_radps2 = 0;
  std::uint64_t seed = 1;
  void validate() const;  // threshold > 0, times >= 0, probability in [0, 1] (ParameterError)
  bool operator==(const AccelerometerSensorModel&) const = default;
};

class AccelerometerSensor final : public Sensor {
 public:
  // The kick shows in the step after the one that holds the impact: a
  // crossing up to this long after a true impact on its arm reports it.
  static constexpr double kAttributionWindow_s = 5e-3;

  // `feed` (not owned; may be null) is read in observe().
  AccelerometerSensor(const AccelerometerSensorModel& model, int arm_count, ArmMotionFeed* feed = nullptr);
  // Notes the true impacts (for the record), then samples what the feed has.
  void observe(double t_s, const std::vector<TrueImpact>& impacts) override;
  void collect(double t_s, std::vector<Detection>& ready) override;
  // The arm's intrinsic rate at t_s (strictly after its previous sample); the
  // acceleration is the difference quotient with the previous sample.
  void sample_rate(double t_s, int arm, double rate_radps);
  // As above, with the acceleration the arm's motor and weight alone gave it
  // over the step ending at t_s (NaN: unknown, the high-pass is used).
  void sample_rate(double t_s, int arm, double rate_radps, double drive_acceleration_radps2);
  // The arm's measured angular acceleration at t_s.
  void sample_acceleration(double t_s, int arm, double acceleration_radps2);
  // Appends, in time order, the events of the detections available by t_s
  // (spurious included).
  using Sensor::collect;

  // Diagnostics: threshold crossings so far (reported or missed), and the
  // largest |residual| (high-pass, or measured minus drive) of each arm so
  // far (to measure the threshold's margin).
  int crossings() const { return crossings_; }
  double peak_high_pass(int arm) const { return arms_[static_cast<std::size_t>(arm)].peak; }

 private:
  struct ArmFilter {
    bool has_rate = false, has_acceleration = false;
    double rate_t_s = 0, rate = 0;
    double acceleration_t_s = 0;
    double low_pass = 0;  // the slow part of the acceleration
    double refractory_until_s = -1e300;
    double peak = 0;
  };
  struct Truth {
    double t_s = 0;
    int arm = 0;
    bool reported = false;  // a crossing has been attributed to it
  };
  AccelerometerSensorModel model_;
  int arm_count_;
  ArmMotionFeed* feed_;
  std::array<ArmFilter, kMaxArms> arms_{};
  std::vector<Truth> truths_;
  std::vector<ArmMotionSample> samples_;
  SensorRandom random_, noise_random_;
  FalseDetections false_detections_;
  DetectionQueue queue_;
  int crossings_ = 0;
  void detect(double t_s, int arm);
  // Takes the arm's rate sample; true, with the difference quotient since its
  // previous sample, when there was one strictly earlier.
  bool take_rate(double t_s, int arm, double rate_radps, double& acceleration_radps2);
  void test_residual(double t_s, int arm, double residual_radps2);
  double noise();
  int attribute(double t_s, int arm);
};

}  // namespace wiper::sensors
