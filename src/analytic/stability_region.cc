#include "analytic/stability_region.h"

#include <cmath>
#include <limits>

#include "analytic/return_map.h"
#include "core/parameter_error.h"

namespace wiper::analytic {

std::optional<Spectrum> orbit_spectrum_at(const WedgeModel& model, Actuation actuation,
                                          OrbitLabel label, double amplitude, double omega_radps,
                                          std::optional<double> rho) {
  try {
    const SinusoidalOrbit orbit =
        sinusoidal_orbit(model, actuation, label, amplitude, omega_radps, rho);
    const Spectrum spectrum = orbit_spectrum(model, orbit);
    if (!std::isfinite(spectrum.spectral_radius)) return std::nullopt;
    return spectrum;
  } catch (const ParameterError&) {
    return std::nullopt;  // no orbit at this amplitude
  }
}

namespace {

struct ScanTarget {
  const WedgeModel& model;
  Actuation actuation;
  OrbitLabel label;
  double omega;
  std::optional<double> rho;
};

bool is_stable(const ScanTarget& target, double amplitude) {
  const auto spectrum = orbit_spectrum_at(target.model, target.actuation, target.label, amplitude,
                                          target.omega, target.rho);
  return spectrum && spectrum->spectral_radius < 1.0;
}

// Bisects between a stable and an unstable amplitude.
double refine_edge(const ScanTarget& target, double stable, double unstable, int refinements) {
  for (int i = 0; i < refinements; ++i) {
    const double middle = 0.5 * (stable + unstable);
    (is_stable(target, middle) ? stable : unstable) = middle;
  }
  return 0.5 * (stable + unstable);
}

}  // namespace

AmplitudeScan stable_amplitudes(const WedgeModel& model, Actuation actuation, OrbitLabel label,
                                const ScanSettings& settings, double omega_radps) {
  AmplitudeScan scan;
  const ScanTarget target{model, actuation, label, omega_radps, settings.rho};
  // With rho known (period-one, or given) the orbit exists above a known
  // minimum; otherwise above the phase relation's existence limit, found on the
  // edge of its domain (a sample grid alone would miss a stable sliver there).
  const bool rho_known = settings.rho || label.is_period_one();
  double start = 0.0;
  if (rho_known) {
    start = minimum_amplitude(model, actuation, label, omega_radps, settings.rho.value_or(1.0));
  } else {
    const auto limit = phase_relation_existence_limit(model, actuation, label, omega_radps);
    if (!limit) {
      scan.minimum_amplitude = std::numeric_limits<double>::quiet_NaN();
      return scan;
    }
    start = limit->amplitude;
  }
  scan.minimum_amplitude = start;
  const double span = settings.max_amplitude - start;
  if (!(span > 0.0)) return scan;
  double previous_amplitude = start;
  bool previous_stable = false;
  for (int i = 1; i <= settings.samples; ++i) {
    // Quadratic spacing: dense near the existence limit, where the stable
    // interval of a nearly degenerate geometry can be a sliver.
    const double u = static_cast<double>(i) / settings.samples;
    const double amplitude = start + span * u * u;
    const bool stable = is_stable(target, amplitude);
    if (stable && !previous_stable) {
      // Right at the existence limit the edge does not decelerate (phi* = 0)
      // and an eigenvalue is 1: the interval opens there if it is stable just above.
      const double just_above = start * (1.0 + 1e-9);
      const double low = i == 1 && is_stable(target, just_above)
                             ? start
                             : refine_edge(target, amplitude, i == 1 ? just_above : previous_amplitude,
                                           settings.refinements);
      scan.stable.push_back({low, settings.max_amplitude});
    } else if (!stable && previous_stable) {
      scan.stable.back().high =
          refine_edge(target, previous_amplitude, amplitude, settings.refinements);
    }
    previous_amplitude = amplitude;
    previous_stable = stable;
  }
  return scan;
}

}  // namespace wiper::analytic
