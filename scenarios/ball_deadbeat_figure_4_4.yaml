# Fig. 4.4: the blind deadbeat law (4.15) with the acceleration gamma_stat
# (4.20), on a ball whose true e is 0.5 while the controller believes 0.7.
# The ball starts on the reference (s, v) = (0, g/2).
#
# Expect: completed, 40 impacts; the post-impact velocity reaches the
# reference (the flights settle on 2 v / g = 1 s) while the impact position
# keeps a static error (about -0.24 m: (4.18) predicts the sign and, for small
# errors of e, the size).
name: ball-deadbeat-figure-4-4
seed: 1
plant:
  kind: ball
  backend: exact
  restitution: 0.5
  arm_min_m: -1
  arm_max_m: 1
controller:
  name: deadbeat
  restitution_estimate: 0.7
  parameters:
    gamma_mps2: gamma_stat
reference:
  segments:
    - from_impact: 1
      position_ref_m: 0
      velocity_ref_mps: 4.905
initial:
  throw: {position_m: 0, velocity_mps: 4.905}
stop:
  impacts: 40
output:
  directory: out/ball-deadbeat-figure-4-4
  write: [impacts, summary, figures]
