#include "analytic/planar_region.h"

#include <cmath>
#include <limits>

#include "analytic/planar_projection.h"
#include "core/parameter_error.h"

namespace wiper::analytic {

std::optional<PlanarVerdict> planar_verdict_at(const PlanarModel& model, OrbitLabel label,
                                               double amplitude, double omega_radps,
                                               const Eigen::Vector4d& start_offset,
                                               const PlanarNewtonSettings& newton) {
  SinusoidalOrbit orbit;
  try {
    orbit = sinusoidal_orbit(wedge_model_of(model), Actuation::kRotational, label, amplitude,
                             omega_radps);
  } catch (const ParameterError&) {
    return std::nullopt;  // no B~ orbit, hence no actuation to follow
  }
  const PlanarReturnMap map(model, orbit);
  auto fixed = planar_newton(map, map.map_fixed_point() + start_offset, newton);
  // A seed carried from another amplitude may be worse than B~ itself.
  if (!fixed && start_offset.squaredNorm() > 0.0)
    fixed = planar_newton(map, map.map_fixed_point(), newton);
  if (!fixed) return std::nullopt;
  return PlanarVerdict{*fixed, fixed->spectrum.spectral_radius < 1.0};
}

namespace {

// The scan's memory: the last solution's offset to B~ seeds the next solve.
struct Follower {
  const PlanarModel& model;
  OrbitLabel label;
  double omega;
  const PlanarNewtonSettings& newton;
  Eigen::Vector4d offset = Eigen::Vector4d::Zero();

  bool stable(double amplitude) {
    const auto verdict = planar_verdict_at(model, label, amplitude, omega, offset, newton);
    if (!verdict) return false;
    offset = verdict->fixed.x - verdict->fixed.map_x;
    return verdict->stable;
  }
};

double refine_edge(Follower& follower, double stable, double unstable, int refinements) {
  for (int i = 0; i < refinements; ++i) {
    const double middle = 0.5 * (stable + unstable);
    (follower.stable(middle) ? stable : unstable) = middle;
  }
  return 0.5 * (stable + unstable);
}

}  // namespace

AmplitudeScan planar_stable_amplitudes(const PlanarModel& model, OrbitLabel label,
                                       const PlanarScanSettings& settings, double omega_radps) {
  const WedgeModel wedge = wedge_model_of(model);
  AmplitudeScan scan;
  double start = 0.0;
  if (label.is_period_one()) {
    start = minimum_amplitude(wedge, Actuation::kRotational, label, omega_radps);
  } else if (const auto limit = phase_relation_existence_limit(wedge, Actuation::kRotational,
                                                                 label, omega_radps)) {
    start = limit->amplitude;
  } else {
    scan.minimum_amplitude = std::numeric_limits<double>::quiet_NaN();
    return scan;
  }
  scan.minimum_amplitude = start;
  const double span = settings.max_amplitude - start;
  if (!(span > 0.0)) return scan;
  Follower follower{model, label, omega_radps, settings.newton};
  // At the limit itself the orbit grazes (phi* = 0); start just above it.
  double previous_amplitude = start * (1.0 + 1e-9);
  bool previous_stable = follower.stable(previous_amplitude);
  if (previous_stable) scan.stable.push_back({start, settings.max_amplitude});
  for (int i = 1; i <= settings.samples; ++i) {
    const double u = static_cast<double>(i) / settings.samples;
    const double amplitude = start + span * u * u;
    const Eigen::Vector4d before = follower.offset;
    const bool stable = follower.stable(amplitude);
    if (stable != previous_stable) {
      const Eigen::Vector4d after = follower.offset;
      follower.offset = before;
      const double edge =
          stable ? refine_edge(follower, amplitude, previous_amplitude, settings.refinements)
                 : refine_edge(follower, previous_amplitude, amplitude, settings.refinements);
      follower.offset = after;
      if (stable) scan.stable.push_back({edge, settings.max_amplitude});
      else scan.stable.back().high = edge;
    }
    previous_amplitude = amplitude;
    previous_stable = stable;
  }
  return scan;
}

}  // namespace wiper::analytic
