# sweeps/fig_6_8_physics.yaml in ideal mode (the arms on their commands, no
# friction) with the machine's geometry (pivots 10 cm apart, a 3 cm puck):
# the rigid-body plant as the exact planar model sees it, to be scored
# against the exact model's region at the same geometry (map.model: planar).
#
#   build/wiper sweep sweeps/fig_6_8_physics_ideal.yaml    # 169 cells
name: fig-6-8-physics-ideal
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
map:
  analytic: period-two
  n: 2
  m: 1
