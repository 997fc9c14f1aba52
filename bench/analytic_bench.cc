// Impacts per second of each analytic model, each iterated on a stable orbit
// so that the state stays bounded for as long as the benchmark runs. The
// rotational map is the baseline that the others are compared with in
// docs/performance.md (ratios measured in the same run).

#include <benchmark/benchmark.h>

#include "analytic/ball_exact.h"
#include "analytic/ball_map.h"
#include "analytic/ball_orbits.h"
#include "analytic/motion.h"
#include "analytic/planar_dynamics.h"
#include "analytic/planar_orbit.h"
#include "analytic/planar_projection.h"
#include "analytic/planar_region.h"
#include "analytic/stability_region.h"
#include "analytic/return_map.h"
#include "analytic/wedge_map.h"
#include "analytic/wedge_orbits.h"
#include "core/units.h"

namespace wiper::analytic {
namespace {

constexpr double kOmega = 1.1 * kPi;

WedgeModel chapter7_wedge() {
  WedgeModel model;
  model.theta_rad = deg_to_rad(40.0);
  model.restitution = 0.7;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  return model;
}

// Drives one wedge map on Chapter 7's period-one orbit (A = 9 deg, or 15 cm of
// linear travel).
template <typename Step>
void iterate_wedge(benchmark::State& bench, Actuation actuation, double amplitude, Step step) {
  const WedgeModel model = chapter7_wedge();
  const SinusoidalOrbit orbit = sinusoidal_orbit(model, actuation, {1, 1}, amplitude, kOmega);
  const OrbitReturnMap map(model, orbit, 1);
  const WedgeMapState start = orbit_state_right(orbit);
  WedgeMapState state = start;
  for (auto _ : bench) {
    const MapStep next = step(model, map.motions(), state);
    state = next.status == MapStatus::kOk ? next.next : start;
    benchmark::DoNotOptimize(state);
  }
  bench.SetItemsProcessed(bench.iterations());
}

void BM_RotationalMap(benchmark::State& bench) {
  iterate_wedge(bench, Actuation::kRotational, deg_to_rad(9.0), step_rotational_map);
}
BENCHMARK(BM_RotationalMap);

void BM_LinearMap(benchmark::State& bench) {
  iterate_wedge(bench, Actuation::kLinear, 0.15, step_linear_map);
}
BENCHMARK(BM_LinearMap);

template <typename Step>
void iterate_ball(benchmark::State& bench, Step step) {
  BallModel model;
  model.restitution = 0.5;
  const double omega = 30.0, amplitude = 0.013;  // Gamma = 1.19: stable
  const SinusoidalMotion paddle(amplitude, omega);
  const BallState start = period_n_orbit(model, amplitude, omega, 1).fixed_point;
  BallState state = start;
  for (auto _ : bench) {
    const BallStep next = step(model, paddle, state);
    state = next.event == BallEvent::kImpact ? next.next : start;
    benchmark::DoNotOptimize(state);
  }
  bench.SetItemsProcessed(bench.iterations());
}

void BM_BallMap(benchmark::State& bench) {
  iterate_ball(bench, [](const BallModel& m, const Motion& p, const BallState& s) {
    return step_ball_map(m, p, s);
  });
}
BENCHMARK(BM_BallMap);

void BM_BallExact(benchmark::State& bench) {
  iterate_ball(bench, [](const BallModel& m, const Motion& p, const BallState& s) {
    return step_ball_exact(m, p, s);
  });
}
BENCHMARK(BM_BallExact);

// The exact planar model on the same operating point, the real robot's
// geometry: pivots 10 cm apart, a 3 cm puck, 1.2 m arms.
void BM_PlanarExact(benchmark::State& bench) {
  PlanarModel model;
  model.geometry.theta_rad = deg_to_rad(40.0);
  model.geometry.pivot_separation_m = static_cast<double>(bench.range(0)) / 100.0;
  model.geometry.puck_radius_m = static_cast<double>(bench.range(1)) / 1000.0;
  model.geometry.edge_length_m = 1.2;
  model.restitution = 0.7;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  const WedgeModel wedge = wedge_model_of(model);
  const SinusoidalOrbit orbit =
      sinusoidal_orbit(wedge, Actuation::kRotational, {1, 1}, deg_to_rad(9.0), kOmega);
  const OrbitReturnMap map(wedge, orbit, 1);
  const PlanarState start = to_planar_state(model.geometry, map.motions(), orbit_state_right(orbit));
  PlanarState state = start;
  for (auto _ : bench) {
    const PlanarEvent event = next_impact(model, map.motions(), state);
    state = event.status == PlanarStatus::kImpact ? event.state : start;
    benchmark::DoNotOptimize(state);
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_PlanarExact)->Args({0, 0})->Args({10, 30});

// Fixed points and regions of the exact planar model (planar_orbit.h,
// planar_region.h) beside their B~ counterparts, each a baseline for the other
// in the same run: one fixed point with its eigenvalues, one theta column of a
// region, at the machine's geometry (pivots 10 cm apart, 3 cm puck).
PlanarModel machine_model(double theta_deg, double e) {
  PlanarModel model;
  model.geometry.theta_rad = deg_to_rad(theta_deg);
  model.geometry.pivot_separation_m = 0.10;
  model.geometry.puck_radius_m = 0.03;
  model.geometry.edge_length_m = 1.2;
  model.restitution = e;
  model.g_mps2 = table_gravity(deg_to_rad(15.0));
  return model;
}

void BM_MapFixedPointSpectrum(benchmark::State& bench) {
  const WedgeModel wedge = wedge_model_of(machine_model(40.0, 0.7));
  for (auto _ : bench) {
    const SinusoidalOrbit orbit =
        sinusoidal_orbit(wedge, Actuation::kRotational, {1, 1}, deg_to_rad(9.0), kOmega);
    benchmark::DoNotOptimize(orbit_spectrum(wedge, orbit));
  }
}
BENCHMARK(BM_MapFixedPointSpectrum)->Unit(benchmark::kMicrosecond);

// The exact return map's Jacobian at its fixed point (planar_orbit.h), by
// argument: 0 central differences, 1 the closed form through the impacts
// (saltation matrices, the default); each the other's baseline.
PlanarJacobian jacobian_method(const benchmark::State& bench) {
  return bench.range(0) == 0 ? PlanarJacobian::kDifferences : PlanarJacobian::kSaltation;
}

void BM_PlanarJacobian(benchmark::State& bench) {
  const PlanarModel model = machine_model(40.0, 0.7);
  const PlanarFixedPoint fixed = planar_fixed_point(model, {1, 1}, deg_to_rad(9.0), kOmega);
  const PlanarReturnMap map(model, sinusoidal_orbit(wedge_model_of(model), Actuation::kRotational,
                                                    {1, 1}, deg_to_rad(9.0), kOmega));
  const PlanarJacobian method = jacobian_method(bench);
  for (auto _ : bench) benchmark::DoNotOptimize(map.jacobian(fixed.x, method));
  bench.SetLabel(to_string(method));
}
BENCHMARK(BM_PlanarJacobian)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_PlanarFixedPointSpectrum(benchmark::State& bench) {
  const PlanarModel model = machine_model(40.0, 0.7);
  PlanarNewtonSettings newton;
  newton.jacobian = jacobian_method(bench);
  for (auto _ : bench)
    benchmark::DoNotOptimize(
        planar_fixed_point(model, {1, 1}, deg_to_rad(9.0), kOmega, std::nullopt, newton));
  bench.SetLabel(to_string(newton.jacobian));
}
BENCHMARK(BM_PlanarFixedPointSpectrum)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One theta of Fig. 6.5(a) at e = 0.7 (the exact figure has 33 thetas x 3 e
// values at its default resolution: multiply by 99 for the whole figure).
void BM_MapRegionColumn(benchmark::State& bench) {
  const WedgeModel wedge = wedge_model_of(machine_model(40.0, 0.7));
  ScanSettings settings;
  settings.max_amplitude = deg_to_rad(60.0);
  for (auto _ : bench)
    benchmark::DoNotOptimize(stable_amplitudes(wedge, Actuation::kRotational, {1, 1}, settings));
}
BENCHMARK(BM_MapRegionColumn)->Unit(benchmark::kMillisecond);

void BM_PlanarRegionColumn(benchmark::State& bench) {
  const PlanarModel model = machine_model(40.0, 0.7);
  PlanarScanSettings settings;
  settings.max_amplitude = deg_to_rad(60.0);
  settings.samples = 40;
  settings.newton.jacobian = jacobian_method(bench);
  for (auto _ : bench)
    benchmark::DoNotOptimize(planar_stable_amplitudes(model, {1, 1}, settings, kOmega));
  bench.SetLabel(to_string(settings.newton.jacobian));
}
BENCHMARK(BM_PlanarRegionColumn)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The whole exact Fig. 6.5(a) as `wiper analytic region 6.5a --model planar
// --puck-radius-m 0.03 --pivot-separation-m 0.1` computes it (B~'s region
// aside): e = 0.5, 0.7, 0.9, theta 5-85 deg in steps of 2.5, 40 amplitude
// samples per theta refined by bisection, arms 100 m long. The goal:
// under 2 minutes on one core.
void BM_PlanarRegionFigure65a(benchmark::State& bench) {
  PlanarScanSettings settings;
  settings.max_amplitude = deg_to_rad(60.0);
  settings.samples = 40;
  settings.newton.jacobian = jacobian_method(bench);
  for (auto _ : bench) {
    for (double e : {0.5, 0.7, 0.9}) {
      for (int i = 0; i <= 32; ++i) {
        PlanarModel model = machine_model(5.0 + 2.5 * i, e);
        model.geometry.edge_length_m = 100.0;
        benchmark::DoNotOptimize(planar_stable_amplitudes(model, {1, 1}, settings, kOmega));
      }
    }
  }
  bench.SetLabel(to_string(settings.newton.jacobian));
}
BENCHMARK(BM_PlanarRegionFigure65a)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace
}  // namespace wiper::analytic
