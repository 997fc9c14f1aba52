# The base of sweeps/fig_6_5_physics.yaml: the sensorless sinusoid (6.62) on
# the rigid-body plant, full mode, e = 0.5. The motor is stiff (500 N m) and
# the contact frictionless, as tests/physics/open_loop_orbit_test.cc found the
# full plant needs to hold the period-one orbit at all (with the default 5 N m
# the arms recoil from each impact and the puck is lost); the arms are 1.2 m,
# since the impacts lie 0.70 m from the vertex. The sweep derives each cell's
# frequency, throw and phase.
name: wiper-physics-period-one
seed: 1
plant:
  kind: wiper
  backend: physics
  theta_deg: 40
  incline_deg: 15
  restitution: 0.5
  friction: 0
  arm_length_m: 1.2
motors:
  torque_limit_nm: 500
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 12
    omega_radps: 4.0734
    m: 1
initial:
  throw: {position_m: [0, 1.0], velocity_mps: [-1, 0]}
stop:
  impacts: 100
  duration_s: 200   # a puck resting in the wedge makes no impacts
output:
  directory: out/wiper-physics-period-one
  write: [impacts, summary]
