# Fig. 6.6's (2, 1) orbit on the rotational map B~ (6.60): the square wedge
# (theta = 45 deg, where the orbit's rho is 1 (6.38)) over e and A under the
# sensorless sinusoid (6.62), each cell started 1% off its own orbit with the
# arms phased for it (6.53), the impacts 0.70 m from the vertex (6.51).
# 1000 impacts per cell: near e = 1 the orbit converges slowly (spectral
# radius 0.99).
#
#   build/wiper sweep sweeps/fig_6_6_map_period_two.yaml   # 400 cells
name: fig-6-6-map-period-two
base: ../scenarios/wiper_period_one_open_loop.yaml
grid:
  plant.restitution: {from: 0.6, to: 0.98, count: 20}
  controller.parameters.amplitude_deg: {from: 2, to: 6.75, count: 20}
set:
  plant.theta_deg: 45
  initial.orbit: {n: 2, m: 1, perturbation: 0.01}
  stop.impacts: 1000
derive:
  omega_for_impact_distance_m: 0.7
  orbit_phases: true
map:
  analytic: period-two
  n: 2
  m: 1
  # The map is the model the region is computed on, so a cell on the orbit
  # matches it to about 1e-5; 0.2% tells it from a nearby motion that a 1%
  # tolerance would count (docs/sweeps.md).
  orbit_tolerance: 0.002
