# Includes base.yaml, overrides a few keys, drops the throw for an orbit.
include: base.yaml
plant:
  restitution: 0.6
controller:
  parameters:
    amplitude_deg: 10
initial:
  throw: ~
  orbit: {n: 1, m: 1}
