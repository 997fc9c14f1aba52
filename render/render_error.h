#pragma once
// A failure of the drawing or encoding machinery (no OSMesa context, a shader
// that does not compile, ffmpeg missing or failing, a frame that cannot be
// written): an output could not be produced (exit code 1). It is a
// report::OutputError, so callers that already report unwritable outputs
// report these the same way.

#include "report/atomic_file.h"

namespace wiper::render {

class RenderError : public report::OutputError {
 public:
  using report::OutputError::OutputError;
};

}  // namespace wiper::render
