# Fig. 6.8 on the rigid-body plant: the cells of sweeps/fig_6_8_map.yaml
# (the (2, 1) period-two at e = 0.5 over theta and A, impacts 0.80 m from
# the vertex, the arms phased for each cell's orbit (6.53)) on the physics
# backend in full mode: finite-mass arms on stiff torque servos (500 N m),
# frictionless contact, the machine's geometry (pivots 10 cm apart, a 3 cm
# puck). Each cell starts just after the orbit's right impact, 1% off it.
# 100 impacts per cell.
#
#   build/wiper sweep sweeps/fig_6_8_physics.yaml    # 169 cells
name: fig-6-8-physics
base: ../scenarios/wiper_period_two_open_loop.yaml
grid:
  plant.theta_deg: {from: 40, to: 46, count: 13}
  controller.parameters.amplitude_deg: {from: 6.6, to: 9, count: 13}
set:
  plant.backend: physics
  plant.physics_mode: full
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
