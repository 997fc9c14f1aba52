#pragma once
// Reference schedules: what a tracking controller should make the object do,
// impact by impact. Impacts are numbered from 1, the first MEASURED impact
// (where the observer cannot run yet: Proposition 1's counting).
//
// A schedule is a list of segments, each active from its first impact on:
//   position_ref   s_rho [m] for the ball; for the wedges the arm's position at
//                  impact (0: the nominal angle, mu_rho* = 0 of (7.4)-(7.8))
//   velocity_ref   v_rho [m/s], the post-impact velocity (deadbeat (4.15))
//   flight_times_s a repeating pattern of reference flight times between
//                  successive impacts (integral form (4.25)-(4.26), Wiper's
//                  (7.6)); e.g. {0.9 T, 1.1 T} for a small period-two (Fig. 7.1)

#include <vector>

namespace wiper::controllers {

struct ReferenceSegment {
  int from_impact = 1;
  double position_ref = 0;
  double velocity_ref = 0;
  std::vector<double> flight_times_s;
};

class ReferenceSchedule {
 public:
  ReferenceSchedule() = default;
  explicit ReferenceSchedule(std::vector<ReferenceSegment> segments);

  bool empty() const { return segments_.empty(); }
  // The segment in force at impact k (the last one whose from_impact <= k; the
  // first segment before it starts).
  const ReferenceSegment& at(int impact) const;
  // The reference flight time from impact k - 1 to impact k, cycling through
  // the pattern of the segment in force at k, counted from that segment's start.
  double flight_time_s(int impact) const;
  const std::vector<ReferenceSegment>& segments() const { return segments_; }

  // Fig. 7.1: period-one (flight pi/omega) until impact 50, then 0.9/1.1 of it
  // until 90, then 0.8/1.2.
  static ReferenceSchedule figure_7_1(double half_period_s);

 private:
  std::vector<ReferenceSegment> segments_;
};

// Refuses unordered segments, empty or non-positive flight patterns where
// flight times are required, and non-finite numbers (ParameterError).
void validate(const ReferenceSchedule& schedule, bool needs_flight_times);

}  // namespace wiper::controllers
