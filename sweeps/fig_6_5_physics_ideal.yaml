# sweeps/fig_6_5_physics.yaml in ideal mode (the arms on their commands, no
# friction) with the machine's geometry (pivots 10 cm apart, a 3 cm puck):
# the rigid-body plant as the exact planar model sees it, to be scored
# against the exact model's region at the same geometry (map.model: planar)
# rather than B~'s.
#
#   build/wiper sweep sweeps/fig_6_5_physics_ideal.yaml      # 289 cells
name: fig-6-5-physics-ideal
base: fig_6_5_physics_base.yaml
grid:
  plant.theta_deg: {from: 20, to: 60, count: 17}
  controller.parameters.amplitude_deg: {from: 4, to: 20, count: 17}
set:
  plant.physics_mode: ideal
derive:
  omega_for_impact_distance_m: 0.7
  throw_at_orbit_apex: true
map:
  analytic: period-one
