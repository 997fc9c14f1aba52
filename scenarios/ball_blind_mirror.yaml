# The blind mirror law (4.16), kappa1 = 0.025 s^2/m^2, on the exact ball
# (e = 0.7): the mirror law of Buehler, Koditschek and Kindlmann with the
# ball's position and energy estimated from impact times only (4.14). Thrown
# from 0.3 m, it brings the ball to the energy of the reference (0, g/2).
#
# Expect: completed, 60 impacts; the flights settle on 2 v / g = 1 s.
name: ball-blind-mirror
seed: 1
plant:
  kind: ball
  backend: exact
  restitution: 0.7
  arm_min_m: -1
  arm_max_m: 1
controller:
  name: blind_mirror
  parameters:
    kappa1: 0.025
reference:
  segments:
    - from_impact: 1
      position_ref_m: 0
      velocity_ref_mps: 4.905
initial:
  throw: {position_m: 0.3, velocity_mps: 0}
stop:
  impacts: 60
output:
  directory: out/ball-blind-mirror
  write: [impacts, summary, figures]
