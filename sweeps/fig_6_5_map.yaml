# Fig. 6.5(a) on the rotational map B~ (6.60): the sensorless sinusoid (6.62)
# over the impact angle theta and the amplitude A at e = 0.5, each cell
# started 2% off its own period-one orbit, the frequency set per cell so that
# the impacts lie 0.70 m from the vertex (6.57), as in the thesis's
# experiments. 100 impacts per cell.
#
#   build/wiper sweep sweeps/fig_6_5_map.yaml
name: fig-6-5-map
base: ../scenarios/wiper_period_one_open_loop.yaml
grid:
  plant.theta_deg: {from: 20, to: 60, count: 21}
  controller.parameters.amplitude_deg: {from: 2, to: 20, count: 19}
set:
  plant.restitution: 0.5
  stop.impacts: 100
derive:
  omega_for_impact_distance_m: 0.7
map:
  analytic: period-one
