# sweeps/fig_6_8_physics.yaml with the pivots moved to d = 2 r cos(theta),
# where the map's lever about the virtual vertex is the puck's own
# (docs/compare.md), in ideal mode (the arms on their commands, no friction):
# the rigid-body plant with nothing but the geometry the map assumes.
#
#   build/wiper sweep sweeps/fig_6_8_physics_lever.yaml    # 169 cells
name: fig-6-8-physics-lever
base: ../scenarios/wiper_period_two_open_loop.yaml
grid:
  plant.theta_deg: {from: 40, to: 46, count: 13}
  controller.parameters.amplitude_deg: {from: 6.6, to: 9, count: 13}
set:
  plant.backend: physics
  plant.physics_mode: ideal
  plant.friction: 0
  plant.arm_length_m: 1.2
  motors.torque_limit_nm: 500
  stop.impacts: 100
  stop.duration_s: 200   # a puck resting in the wedge makes no impacts
derive:
  omega_for_impact_distance_m: 0.8
  orbit_phases: true
  lever_exact_pivots: true
map:
  analytic: period-two
  n: 2
  m: 1
  # Here the exact orbit is the map's, and a cell on it matches it to 1e-4:
  # 0.2% tells it from a nearby motion, as on the map.
  orbit_tolerance: 0.002
