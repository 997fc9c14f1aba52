# Fig. 6.6 on the rotational map B~ (6.60): the square wedge (theta = 45 deg)
# over the coefficient of restitution e and the amplitude A, the (1, 1)
# period-one orbit under the sensorless sinusoid (6.62). Each cell starts 2%
# off its own orbit with the arms phased for it (6.58), the frequency set so
# that the impacts lie 0.70 m from the vertex (6.57). 1000 impacts per cell:
# near e = 1 the orbit converges slowly (spectral radius 0.99).
# sweeps/fig_6_6_map_period_two.yaml does the same for the (2, 1) orbit.
#
#   build/wiper sweep sweeps/fig_6_6_map.yaml        # 400 cells
name: fig-6-6-map
base: ../scenarios/wiper_period_one_open_loop.yaml
grid:
  plant.restitution: {from: 0.2, to: 0.95, count: 16}
  controller.parameters.amplitude_deg: {from: 1.6, to: 40, count: 25}
set:
  plant.theta_deg: 45
  stop.impacts: 1000
derive:
  omega_for_impact_distance_m: 0.7
  orbit_phases: true
map:
  analytic: period-one
  # The map is the model the region is computed on, so a cell on the orbit
  # matches it to about 1e-5; 0.2% tells it from a nearby motion that a 1%
  # tolerance would count (docs/sweeps.md).
  orbit_tolerance: 0.002
