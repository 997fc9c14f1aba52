# Fig. 6.5(a) on the rigid-body plant: the first period-one orbit (n = m = 1)
# over the impact angle theta and the amplitude A at e = 0.5, beside the
# analytic region of the rotational map B~ (6.60). Each cell's frequency puts
# the impacts 0.70 m from the vertex (6.57), as in the thesis's experiments,
# and the puck is thrown from the apex of that cell's orbit with the arms in
# phase (6.58). 100 impacts per cell; a cell counts as on the orbit when its
# last quarter's flights, impact positions and phases match the orbit's to 1%.
#
#   build/wiper sweep sweeps/fig_6_5_physics.yaml            # about 300 cells
name: fig-6-5-physics
base: fig_6_5_physics_base.yaml
grid:
  plant.theta_deg: {from: 20, to: 60, count: 17}
  controller.parameters.amplitude_deg: {from: 4, to: 20, count: 17}
derive:
  omega_for_impact_distance_m: 0.7
  throw_at_orbit_apex: true
map:
  analytic: period-one
