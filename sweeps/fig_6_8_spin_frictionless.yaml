# The spin hypothesis over Fig. 6.8's region: the cells of
# sweeps/fig_6_8_physics_lever.yaml (lever-exact pivots) in full mode, with
# heavy arms (20 kg, 1000 N m servos) so that their recoil hardly changes the
# realised e, frictionless. sweeps/fig_6_8_spin_friction.yaml is the same
# with friction 0.1; the pair tells what friction does.
#
#   build/wiper sweep sweeps/fig_6_8_spin_frictionless.yaml    # 169 cells
name: fig-6-8-spin-frictionless
base: ../scenarios/wiper_period_two_open_loop.yaml
grid:
  plant.theta_deg: {from: 40, to: 46, count: 13}
  controller.parameters.amplitude_deg: {from: 6.6, to: 9, count: 13}
set:
  plant.backend: physics
  plant.physics_mode: full
  plant.friction: 0
  plant.arm_mass_kg: 20
  plant.arm_length_m: 1.2
  motors.torque_limit_nm: 1000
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
