#pragma once
// The data behind the thesis's stability figures, computed from the maps:
//   Fig. 6.5  stable amplitude intervals of a period-one orbit over theta, per e;
//   Fig. 6.6  the square wedge (theta = 45 deg, rho = 1) over e, rotational
//             actuation (B~^2) beside the double bouncing ball (6.43) with
//             sqrt(2) A replaced by A R*;
//   Fig. 6.8  the (theta, A) cells where a period-two orbit is stable, per e.
// Amplitudes are radians (rotational actuation throughout).

#include <vector>

#include "analytic/stability_region.h"

namespace wiper::analytic {

struct ThetaGrid {
  double first_deg = 1.0, last_deg = 89.0, step_deg = 1.0;
  std::vector<double> values_deg() const;
};

struct ThetaRegionRow {
  double e = 0, theta_deg = 0;
  AmplitudeScan scan;
};
std::vector<ThetaRegionRow> theta_region(OrbitLabel label, const std::vector<double>& e_values,
                                         const ThetaGrid& thetas, double g_mps2,
                                         const ScanSettings& settings);

// (6.43) for the square wedge, sqrt(2) A -> A R*: the amplitudes of the double
// bouncing ball's stable window, using R* omega^2 / g of (6.42).
AmplitudeInterval double_ball_window(OrbitLabel label, double e);

struct SquareRegionRow {
  OrbitLabel label;
  double e = 0;
  AmplitudeScan rotational;
  AmplitudeInterval double_ball;
};
std::vector<SquareRegionRow> square_region(const std::vector<OrbitLabel>& labels,
                                           const std::vector<double>& e_values, double g_mps2,
                                           const ScanSettings& settings);

struct PeriodTwoCell {
  double e = 0, theta_deg = 0, amplitude_rad = 0;
  bool exists = false;
  double rho = 0, spectral_radius = 0;
  bool stable = false;
};
std::vector<PeriodTwoCell> period_two_cells(OrbitLabel label, const std::vector<double>& e_values,
                                            const ThetaGrid& thetas,
                                            const std::vector<double>& amplitudes_rad,
                                            double g_mps2);

}  // namespace wiper::analytic
