# Fig. 6.8 on the rotational map B~ (6.60): the (n, m) = (2, 1) period-two
# orbit, the "shower", under the sensorless sinusoid (6.62) over the impact
# angle theta and the amplitude A at e = 0.5, around the thesis's stable
# region and the lab's point (43 deg, 7.45 deg). Each cell starts 1% off its
# own orbit, the arms phased for it (6.53), the frequency set so that its
# impacts lie 0.80 m from the vertex (6.51), as in
# scenarios/wiper_period_two_open_loop.yaml. 300 impacts per cell.
#
#   build/wiper sweep sweeps/fig_6_8_map.yaml        # 625 cells, about a minute
name: fig-6-8-map
base: ../scenarios/wiper_period_two_open_loop.yaml
grid:
  plant.theta_deg: {from: 40, to: 46, count: 25}
  controller.parameters.amplitude_deg: {from: 6.6, to: 9, count: 25}
set:
  stop.impacts: 300
derive:
  omega_for_impact_distance_m: 0.8
  orbit_phases: true
map:
  analytic: period-two
  n: 2
  m: 1
  # The map is the model the region is computed on, so a cell on the orbit
  # matches it to about 1e-5; 0.2% tells it from a nearby motion that a 1%
  # tolerance would count (docs/sweeps.md).
  orbit_tolerance: 0.002
