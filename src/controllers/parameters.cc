#include "controllers/parameters.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "core/parameter_error.h"

namespace wiper::controllers {

double ParameterValues::number(const std::string& name) const {
  const auto found = values_.find(name);
  if (found == values_.end()) throw std::logic_error("undeclared controller parameter " + name);
  return found->second.number;
}

const std::string& ParameterValues::symbol(const std::string& name) const {
  const auto found = values_.find(name);
  if (found == values_.end()) throw std::logic_error("undeclared controller parameter " + name);
  return found->second.symbol;
}

std::optional<std::string> nearest_name(const std::string& name,
                                        const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      size_t diagonal = row[0];
      row[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        const size_t above = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  std::optional<std::string> best;
  size_t best_distance = 0;
  for (const std::string& candidate : candidates) {
    const size_t d = distance(name, candidate);
    if (!best || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  // Only a plausible misspelling: at most a third of the name wrong.
  if (best && best_distance > std::max<size_t>(2, name.size() / 3)) return std::nullopt;
  return best;
}

namespace {

std::string range_text(const ParameterSpec& spec) {
  // append() rather than operator+: g++ 12 warns falsely (-Wrestrict) on the latter.
  std::string text = "[";
  text.append(format_number(spec.min)).append(", ").append(format_number(spec.max)).append("]");
  if (!spec.unit.empty()) text.append(" ").append(spec.unit);
  for (const std::string& symbol : spec.symbols) text.append(" or ").append(symbol);
  return text;
}

ParameterValue parse_value(const std::string& qualified, const ParameterSpec& spec,
                           const std::string& text) {
  if (std::find(spec.symbols.begin(), spec.symbols.end(), text) != spec.symbols.end())
    return {0.0, text};
  double number = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (error != std::errc() || end != text.data() + text.size())
    throw ParameterError(qualified, "'" + text + "'", range_text(spec), "not a number");
  if (!(number >= spec.min && number <= spec.max))
    throw ParameterError(qualified, text + (spec.unit.empty() ? "" : " " + spec.unit),
                         range_text(spec));
  return {number, ""};
}

}  // namespace

ParameterValues validate_parameters(const std::string& controller,
                                    const std::vector<ParameterSpec>& specs,
                                    const std::map<std::string, std::string>& given) {
  std::vector<std::string> names;
  for (const ParameterSpec& spec : specs) names.push_back(spec.name);
  for (const auto& [name, text] : given) {
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const auto suggestion = nearest_name(name, names);
    std::string allowed = "one of:";
    for (const std::string& n : names) allowed += " " + n;
    if (names.empty()) allowed = "no parameters";
    throw ParameterError(controller + "." + name, "'" + text + "'", allowed,
                         suggestion ? "unknown parameter; did you mean " + *suggestion + "?"
                                    : "unknown parameter");
  }
  std::map<std::string, ParameterValue> values;
  for (const ParameterSpec& spec : specs) {
    const auto found = given.find(spec.name);
    values[spec.name] = found == given.end()
                            ? ParameterValue{spec.default_value, ""}
                            : parse_value(controller + "." + spec.name, spec, found->second);
  }
  return ParameterValues(std::move(values));
}

}  // namespace wiper::controllers
