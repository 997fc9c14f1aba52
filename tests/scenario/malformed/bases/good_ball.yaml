# A valid ball scenario that the malformed cases include and break.
plant:
  kind: ball
  backend: exact
  restitution: 0.5
controller:
  name: deadbeat
reference:
  segments:
    - from_impact: 1
      velocity_ref_mps: 2.5
initial:
  throw: {position_m: 0.3}
stop:
  duration_s: 30
