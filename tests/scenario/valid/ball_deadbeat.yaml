# The blind deadbeat law (4.5)-(4.7) on the exact ball, tracking an apex that
# rises at impact 20.
plant:
  kind: ball
  backend: exact
  restitution: 0.5
  arm_min_m: -0.3
  arm_max_m: 0.3
controller:
  name: deadbeat
  parameters:
    gamma_mps2: gamma_stat
    window: 0.3
  tick_s: 0.0005
reference:
  segments:
    - from_impact: 1
      position_ref_m: 0
      velocity_ref_mps: 2.5
    - from_impact: 20
      velocity_ref_mps: 3
initial:
  throw: {position_m: 0.3, velocity_mps: 0}
stop:
  duration_s: 30
