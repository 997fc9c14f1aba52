#pragma once
// User-facing errors about parameters. A refused parameter always names itself,
// its value (in the unit the user gave it) and the allowed range, so that the
// message alone tells what to change.

#include <stdexcept>
#include <string>

namespace wiper {

class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string name, std::string value, std::string allowed,
                 std::string reason = {});
  const std::string& name() const { return name_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string name_, value_, allowed_;
};

// How a bound of a range is checked.
enum class Bound { kOpen, kClosed };

// Throws ParameterError unless lo <= value <= hi (or lo < value < hi for open
// bounds). `unit` is printed after the numbers ("deg", "m/s^2", ...). NaN is
// always refused.
void require_in_range(const std::string& name, double value, double lo, double hi,
                      Bound lo_bound, Bound hi_bound, const std::string& unit = {});
void require_positive(const std::string& name, double value, const std::string& unit = {});

// Formats a double for messages: shortest form that reads back to the same value.
std::string format_number(double value);

}  // namespace wiper
