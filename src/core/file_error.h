#pragma once
// The error a malformed input file becomes: the file and line, what was found
// and what was expected, e.g.
//   run/trajectory.csv:12: column x_m: "1.2.3" is not a number; expected a
//   number in C locale or nan
// It is a ParameterError: a bad file is bad input (exit code 2), refused
// before anything is drawn or written. Each reader derives its own kind
// (render::RecordingError, html_report::ReportInputError) so that a caller can
// tell whose input was bad.

#include <string>

#include "core/parameter_error.h"

namespace wiper {

class FileError : public ParameterError {
 public:
  // line 0: the file as a whole (missing, empty).
  FileError(std::string file, int line, std::string problem, std::string expected = {});
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace wiper
