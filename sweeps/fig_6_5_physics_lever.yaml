# sweeps/fig_6_5_physics.yaml with the pivots moved to d = 2 r cos(theta),
# where the map's lever about the virtual vertex is the puck's own
# (docs/compare.md), in ideal mode (the arms on their commands, no
# friction): does the period-one region of B~ hold on the rigid-body plant
# once the geometry is the one the map assumes?
#
#   build/wiper sweep sweeps/fig_6_5_physics_lever.yaml      # 289 cells
name: fig-6-5-physics-lever
base: fig_6_5_physics_base.yaml
grid:
  plant.theta_deg: {from: 20, to: 60, count: 17}
  controller.parameters.amplitude_deg: {from: 4, to: 20, count: 17}
set:
  plant.physics_mode: ideal
derive:
  lever_exact_pivots: true
  omega_for_impact_distance_m: 0.7
  throw_at_orbit_apex: true
map:
  analytic: period-one
