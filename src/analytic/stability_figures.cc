#include "analytic/stability_figures.h"

#include <cmath>

#include "analytic/return_map.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

namespace {
// Frequency only scales time (Section 6.5); any value gives the same regions.
constexpr double kOmega = 1.1 * kPi;

WedgeModel wedge(double theta_rad, double e, double g) {
  WedgeModel model;
  model.theta_rad = theta_rad;
  model.restitution = e;
  model.g_mps2 = g;
  model.validate();
  return model;
}
}  // namespace

std::vector<double> ThetaGrid::values_deg() const {
  require_in_range("theta step_deg", step_deg, 0.0, 90.0, Bound::kOpen, Bound::kOpen, "deg");
  std::vector<double> values;
  const int count = static_cast<int>(std::floor((last_deg - first_deg) / step_deg + 1e-9)) + 1;
  for (int i = 0; i < count; ++i) values.push_back(first_deg + i * step_deg);
  return values;
}

std::vector<ThetaRegionRow> theta_region(OrbitLabel label, const std::vector<double>& e_values,
                                         const ThetaGrid& thetas, double g_mps2,
                                         const ScanSettings& settings) {
  std::vector<ThetaRegionRow> rows;
  for (double e : e_values) {
    for (double theta_deg : thetas.values_deg()) {
      const WedgeModel model = wedge(deg_to_rad(theta_deg), e, g_mps2);
      rows.push_back({e, theta_deg, stable_amplitudes(model, Actuation::kRotational, label, settings,
                                                  kOmega)});
    }
  }
  return rows;
}

AmplitudeInterval double_ball_window(OrbitLabel label, double e) {
  const double lower = label.n * kPi * (1.0 - e) / (1.0 + e);     // (6.43), left
  const double upper = std::sqrt(lower * lower + 1.0);             // (6.43), right
  const double R_omega2_over_g =
      0.5 * kPi * kPi * (2 * label.m - 1) * (2 * label.n - 2 * label.m + 1);  // (6.42)
  return {lower / R_omega2_over_g, upper / R_omega2_over_g};
}

std::vector<SquareRegionRow> square_region(const std::vector<OrbitLabel>& labels,
                                           const std::vector<double>& e_values, double g_mps2,
                                           const ScanSettings& settings) {
  ScanSettings square = settings;
  square.rho = 1.0;  // (6.38): the square wedge's orbits have rho = 1
  std::vector<SquareRegionRow> rows;
  for (OrbitLabel label : labels) {
    for (double e : e_values) {
      const WedgeModel model = wedge(deg_to_rad(45.0), e, g_mps2);
      rows.push_back({label, e, stable_amplitudes(model, Actuation::kRotational, label, square, kOmega),
                      double_ball_window(label, e)});
    }
  }
  return rows;
}

std::vector<PeriodTwoCell> period_two_cells(OrbitLabel label, const std::vector<double>& e_values,
                                            const ThetaGrid& thetas,
                                            const std::vector<double>& amplitudes_rad,
                                            double g_mps2) {
  std::vector<PeriodTwoCell> cells;
  for (double e : e_values) {
    for (double theta_deg : thetas.values_deg()) {
      const WedgeModel model = wedge(deg_to_rad(theta_deg), e, g_mps2);
      for (double amplitude : amplitudes_rad) {
        PeriodTwoCell cell{e, theta_deg, amplitude, false, 0.0, 0.0, false};
        try {
          const SinusoidalOrbit orbit =
              sinusoidal_orbit(model, Actuation::kRotational, label, amplitude, kOmega);
          const Spectrum spectrum = orbit_spectrum(model, orbit);
          cell.exists = true;
          cell.rho = orbit.kinematics.rho;
          cell.spectral_radius = spectrum.spectral_radius;
          cell.stable = spectrum.spectral_radius < 1.0;
        } catch (const ParameterError&) {
          // No orbit at this cell: left as not existing.
        }
        cells.push_back(cell);
      }
    }
  }
  return cells;
}

}  // namespace wiper::analytic
