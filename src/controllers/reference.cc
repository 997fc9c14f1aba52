#include "controllers/reference.h"

#include <cmath>
#include <string>

#include "core/parameter_error.h"

namespace wiper::controllers {

ReferenceSchedule::ReferenceSchedule(std::vector<ReferenceSegment> segments)
    : segments_(std::move(segments)) {}

const ReferenceSegment& ReferenceSchedule::at(int impact) const {
  const ReferenceSegment* current = &segments_.front();
  for (const ReferenceSegment& segment : segments_)
    if (segment.from_impact <= impact) current = &segment;
  return *current;
}

double ReferenceSchedule::flight_time_s(int impact) const {
  const ReferenceSegment& segment = at(impact);
  if (segment.flight_times_s.empty()) return NAN;
  const int count = static_cast<int>(segment.flight_times_s.size());
  const int offset = std::max(0, impact - segment.from_impact);
  return segment.flight_times_s[offset % count];
}

ReferenceSchedule ReferenceSchedule::figure_7_1(double half_period_s) {
  const double T = half_period_s;
  return ReferenceSchedule({{1, 0.0, 0.0, {T}},
                            {50, 0.0, 0.0, {0.9 * T, 1.1 * T}},
                            {90, 0.0, 0.0, {0.8 * T, 1.2 * T}}});
}

void validate(const ReferenceSchedule& schedule, bool needs_flight_times) {
  if (schedule.empty())
    throw ParameterError("reference", "empty", "at least one segment");
  int previous = 0;
  for (size_t i = 0; i < schedule.segments().size(); ++i) {
    const ReferenceSegment& segment = schedule.segments()[i];
    const std::string where = "reference[" + std::to_string(i) + "]";
    if (segment.from_impact <= previous)
      throw ParameterError(where + ".from_impact", std::to_string(segment.from_impact),
                           "> " + std::to_string(previous), "segments must start in order");
    previous = segment.from_impact;
    if (!std::isfinite(segment.position_ref) || !std::isfinite(segment.velocity_ref))
      throw ParameterError(where, "non-finite", "finite position and velocity references");
    if (needs_flight_times && segment.flight_times_s.empty())
      throw ParameterError(where + ".flight_times_s", "empty", "at least one flight time");
    for (double flight : segment.flight_times_s)
      require_positive(where + ".flight_times_s", flight, "s");
  }
}

}  // namespace wiper::controllers
