#pragma once
// Typed, validated controller parameters. Each controller declares its
// parameters (name, unit, default, allowed range, and symbolic values such as
// "gamma_stat"); user input arrives as text (command line, scenario file) and is
// checked against the declaration: an unknown name is refused with the nearest
// valid one, a value outside its range with the range.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wiper::controllers {

struct ParameterSpec {
  std::string name;
  std::string unit;          // "" for dimensionless
  double default_value = 0;  // used when the user gives none; NaN: none (the parameter is optional)
  double min = 0, max = 0;   // closed range
  std::string description;
  // Symbolic values accepted instead of a number (e.g. gamma_stat (4.20)); the
  // controller resolves them at reset, when it knows its constants.
  std::vector<std::string> symbols = {};
};

struct ParameterValue {
  double number = 0;
  std::string symbol;  // non-empty when a symbolic value was given
};

class ParameterValues {
 public:
  ParameterValues() = default;
  explicit ParameterValues(std::map<std::string, ParameterValue> values)
      : values_(std::move(values)) {}
  // The value of a declared parameter (throws std::logic_error otherwise).
  double number(const std::string& name) const;
  const std::string& symbol(const std::string& name) const;
  bool is_symbol(const std::string& name) const { return !symbol(name).empty(); }

 private:
  std::map<std::string, ParameterValue> values_;
};

// Checks `given` (name -> text) against `specs`; throws wiper::ParameterError
// naming "<controller>.<parameter>", the value and the allowed range (or, for
// an unknown name, the nearest declared one).
ParameterValues validate_parameters(const std::string& controller,
                                    const std::vector<ParameterSpec>& specs,
                                    const std::map<std::string, std::string>& given);

// The declared name closest to `name` (edit distance), for "did you mean".
std::optional<std::string> nearest_name(const std::string& name,
                                        const std::vector<std::string>& candidates);

}  // namespace wiper::controllers
