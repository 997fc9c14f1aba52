#pragma once
// The error a directory that cannot be reported becomes: the file, the line
// (0: the file as a whole) and what was wrong, e.g.
//   out/run/summary.json:14: key steady_state.flight_mean_s: "abc" is not a
//   number; expected a number or null
// It is a ParameterError: a bad directory is bad input (exit code 2), refused
// before any page is written.

#include <string>

#include "core/parameter_error.h"

namespace wiper::html_report {

class ReportInputError : public ParameterError {
 public:
  ReportInputError(std::string file, int line, std::string problem, std::string expected = {});
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace wiper::html_report
