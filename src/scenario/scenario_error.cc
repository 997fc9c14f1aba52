#include "scenario/scenario_error.h"

namespace wiper::scenario {

namespace {
// "file:line:column: key: problem; expected ...; did you mean ...?"
std::string compose(const SourceLocation& where, const std::string& key_path,
                    const std::string& problem, const std::string& expected,
                    const std::string& suggestion) {
  std::string message = where.text() + ": ";
  if (!key_path.empty()) message.append(key_path).append(": ");
  message.append(problem);
  if (!expected.empty()) message.append("; expected ").append(expected);
  if (!suggestion.empty()) message.append("; did you mean ").append(suggestion).append("?");
  return message;
}
}  // namespace

std::string SourceLocation::text() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ScenarioError::ScenarioError(SourceLocation where, std::string key_path, std::string problem,
                             std::string expected, std::string suggestion)
    : ParameterError(key_path, problem, expected, suggestion),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)),
      expected_(std::move(expected)),
      suggestion_(std::move(suggestion)),
      message_(compose(where_, key_path_, problem_, expected_, suggestion_)) {}

}  // namespace wiper::scenario
