#pragma once
// The error every refusal of a scenario becomes: where (file:line:column, or
// the --set assignment that brought the value), which key (its full path,
// e.g. controller.parameters.kappa_fb), what is wrong, what was expected, and
// for a misspelt name the nearest valid one. The message alone tells the user
// what to change, so the CLI prints what() and nothing else.
//
// It is a ParameterError so that every caller that already refuses bad input
// (exit code 2, nothing runs) refuses a bad scenario the same way; what() is
// the located message above, not ParameterError's "invalid name = value".

#include <string>

#include "core/parameter_error.h"

namespace wiper::scenario {

// Where a value of a scenario came from.
struct SourceLocation {
  std::string file;  // the file as the user named it, or "--set key=value"
  int line = 0;      // 1-based; 0 when the source has no lines (the command line)
  int column = 0;    // 1-based
  // "file:line:column", or "file" alone without a line.
  std::string text() const;
  bool operator==(const SourceLocation&) const = default;
};

class ScenarioError : public ParameterError {
 public:
  ScenarioError(SourceLocation where, std::string key_path, std::string problem,
                std::string expected, std::string suggestion = {});
  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }  // empty for a file-level error
  const std::string& problem() const { return problem_; }
  const std::string& expected() const { return expected_; }
  const std::string& suggestion() const { return suggestion_; }  // the nearest valid name, or ""
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  SourceLocation where_;
  std::string key_path_, problem_, expected_, suggestion_, message_;
};

}  // namespace wiper::scenario
