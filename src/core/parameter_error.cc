#include "core/parameter_error.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace wiper {

namespace {
std::string compose(const std::string& name, const std::string& value,
                    const std::string& allowed, const std::string& reason) {
  std::string message = "invalid " + name + " = " + value + ": allowed " + allowed;
  if (!reason.empty()) message += " (" + reason + ")";
  return message;
}
}  // namespace

ParameterError::ParameterError(std::string name, std::string value, std::string allowed,
                               std::string reason)
    : std::invalid_argument(compose(name, value, allowed, reason)),
      name_(std::move(name)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void require_in_range(const std::string& name, double value, double lo, double hi,
                      Bound lo_bound, Bound hi_bound, const std::string& unit) {
  const bool lo_ok = lo_bound == Bound::kClosed ? value >= lo : value > lo;
  const bool hi_ok = hi_bound == Bound::kClosed ? value <= hi : value < hi;
  if (lo_ok && hi_ok) return;  // NaN fails both comparisons and lands below.
  const std::string suffix = unit.empty() ? "" : " " + unit;
  std::string allowed = (lo_bound == Bound::kClosed ? "[" : "(") + format_number(lo) + ", " +
                        format_number(hi) + (hi_bound == Bound::kClosed ? "]" : ")") + suffix;
  throw ParameterError(name, format_number(value) + suffix, allowed);
}

void require_positive(const std::string& name, double value, const std::string& unit) {
  require_in_range(name, value, 0.0, std::numeric_limits<double>::infinity(), Bound::kOpen,
                   Bound::kOpen, unit);
}

}  // namespace wiper
