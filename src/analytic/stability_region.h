#pragma once
// Parametric stability regions (Section 6.5, Figs. 6.5, 6.6 and 6.8): the
// amplitudes at which an orbit exists and is exponentially stable.

#include <optional>
#include <vector>

#include "analytic/jacobian.h"
#include "analytic/wedge_orbits.h"

namespace wiper::analytic {

struct AmplitudeInterval {
  double low = 0, high = 0;  // rad (rotational) or m (linear)
};

struct AmplitudeScan {
  // Existence limit: (6.58) for period-one orbits, the phase relation's
  // (phase_relation_existence_limit) otherwise; NaN when the orbit never exists.
  double minimum_amplitude = 0;
  std::vector<AmplitudeInterval> stable;  // disjoint, increasing
};

struct ScanSettings {
  double max_amplitude = 0.8;  // upper end of the scan (rad or m)
  // Fixes the energy split rho (e.g. rho = 1 in the square wedge, Section
  // 6.5.2); unset, period-two orbits take rho from the phase relation (6.52).
  std::optional<double> rho;
  int samples = 400;           // grid before the edges are refined
  int refinements = 48;        // bisection steps per edge
};

// The verdict at one amplitude: nullopt when the orbit does not exist there or
// leaves the map's domain.
std::optional<Spectrum> orbit_spectrum_at(const WedgeModel& model, Actuation actuation,
                                          OrbitLabel label, double amplitude, double omega_radps,
                                          std::optional<double> rho = std::nullopt);

// Scans the amplitude from the existence limit up to settings.max_amplitude and
// returns the intervals where every eigenvalue lies inside the unit circle.
// The frequency only scales time (Section 6.5) and does not change the result.
AmplitudeScan stable_amplitudes(const WedgeModel& model, Actuation actuation, OrbitLabel label,
                                const ScanSettings& settings = {}, double omega_radps = 3.0);

}  // namespace wiper::analytic
