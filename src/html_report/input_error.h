#pragma once
// The error a directory that cannot be reported becomes (core/file_error.h),
// e.g.
//   out/run/summary.json:14: key steady_state.flight_mean_s: "abc" is not a
//   number; expected a number or null
// refused before any page is written.

#include "core/file_error.h"

namespace wiper::html_report {

class ReportInputError : public FileError {
 public:
  using FileError::FileError;
};

}  // namespace wiper::html_report
