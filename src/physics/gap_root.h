#pragma once
// The instant an object's surface meets a translating plate inside a step. In
// a step both the object's flight (constant gravity) and the plate's motion (a
// command's quadratic, or Bullet's constant rate) are quadratics in time, so
// the gap is one too and its root has a closed form: exact to rounding.

namespace wiper::physics {

// The gap c0 + c1 tau + c2 tau^2 is positive at tau_lo and not positive at
// tau_hi (tau_lo < tau_hi): returns the tau in [tau_lo, tau_hi] where it
// closes. If the signs do not bracket a root, returns tau_lo when the gap is
// already closed there and tau_hi otherwise (the caller's fallback).
double closing_root(double c0, double c1, double c2, double tau_lo, double tau_hi);

}  // namespace wiper::physics
