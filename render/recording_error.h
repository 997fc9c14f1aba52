#pragma once
// The error a malformed recording becomes (core/file_error.h), e.g.
//   run/trajectory.csv:12: column x_m: "1.2.3" is not a number; expected a
//   number in C locale or nan
// refused before anything is drawn.

#include "core/file_error.h"

namespace wiper::render {

class RecordingError : public FileError {
 public:
  using FileError::FileError;
};

}  // namespace wiper::render
