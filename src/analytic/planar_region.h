#pragma once
// Stability regions of the exact planar model (planar_orbit.h): the amplitudes
// at which the exact model, driven by B~'s orbit's arm motions, has a periodic
// orbit near B~'s that is exponentially stable. The scan follows the orbit in
// the amplitude (each Newton solve starts from the previous one's offset to
// B~'s fixed point), as B~'s scans do (stability_region.h).

#include <optional>
#include <vector>

#include "analytic/planar_orbit.h"
#include "analytic/stability_region.h"

namespace wiper::analytic {

struct PlanarScanSettings {
  double max_amplitude = 0.8;  // rad
  int samples = 60;            // grid (quadratic spacing from the existence limit)
  int refinements = 14;        // bisection steps per edge
  PlanarNewtonSettings newton;
};

// The exact verdict at one amplitude: nullopt when B~ has no orbit there (no
// actuation to drive) or Newton finds none. `start_offset` (x - x_B~) seeds Newton.
struct PlanarVerdict {
  PlanarFixedPoint fixed;
  bool stable = false;
};
std::optional<PlanarVerdict> planar_verdict_at(const PlanarModel& model, OrbitLabel label,
                                               double amplitude, double omega_radps,
                                               const Eigen::Vector4d& start_offset,
                                               const PlanarNewtonSettings& newton = {});

// The stable amplitude intervals of the exact model, from B~'s existence limit
// (6.58)/(6.52) to settings.max_amplitude.
AmplitudeScan planar_stable_amplitudes(const PlanarModel& model, OrbitLabel label,
                                       const PlanarScanSettings& settings, double omega_radps);

}  // namespace wiper::analytic
