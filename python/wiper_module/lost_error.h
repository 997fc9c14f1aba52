#pragma once
// A puck or ball that leaves the model during a one-step map: Python's
// wiper.LostError (a RuntimeError), not a ValueError, since the arguments
// were valid.

#include <stdexcept>

namespace wiper::python {

class LostError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wiper::python
