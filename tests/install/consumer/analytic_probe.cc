// The period-one orbit of the rotational map B~ (6.60) under the sinusoid
// (6.62), computed through the installed wiper::analytic: its flight time
// (6.44) and the spectral radius of its Jacobian, printed to the last bit
// (%.17g) for comparison with `wiper analytic fixed-point --json`.
//
//   analytic_probe THETA_DEG E G_MPS2 AMPLITUDE_DEG OMEGA_RADPS

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "analytic/return_map.h"
#include "analytic/wedge_orbits.h"
#include "core/units.h"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: analytic_probe THETA_DEG E G_MPS2 AMPLITUDE_DEG OMEGA_RADPS\n");
    return 2;
  }
  try {
    wiper::analytic::WedgeModel model;
    model.theta_rad = wiper::deg_to_rad(std::strtod(argv[1], nullptr));
    model.restitution = std::strtod(argv[2], nullptr);
    model.g_mps2 = std::strtod(argv[3], nullptr);
    model.validate();
    const wiper::analytic::SinusoidalOrbit orbit = wiper::analytic::sinusoidal_orbit(
        model, wiper::analytic::Actuation::kRotational, {1, 1},
        wiper::deg_to_rad(std::strtod(argv[4], nullptr)), std::strtod(argv[5], nullptr));
    const wiper::analytic::Spectrum spectrum = wiper::analytic::orbit_spectrum(model, orbit);
    std::printf("flight_right_s %.17g\nspectral_radius %.17g\n", orbit.kinematics.flight_right_s,
                spectrum.spectral_radius);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "analytic_probe: %s\n", error.what());
    return 1;
  }
  return 0;
}
