# Proposition 1 and Fig. 4.3: the blind deadbeat law (4.15) on the exact
# bouncing ball, e = 0.7, gamma_dyn (4.21). The ball is thrown from 0.3 m at
# 6 m/s; the reference (s, v) = (0, g/2) switches to (0.2 m, 0.6 g) at the
# 7th impact.
#
# Expect: completed, 15 impacts; from the 3rd measured impact on the impacts
# are on the reference (0 m, then 0.2 m from the 7th).
name: ball-deadbeat-figure-4-3
seed: 1
plant:
  kind: ball
  backend: exact
  restitution: 0.7
  arm_min_m: -1
  arm_max_m: 1
controller:
  name: deadbeat
  parameters:
    gamma_mps2: gamma_dyn
reference:
  segments:
    - from_impact: 1
      position_ref_m: 0
      velocity_ref_mps: 4.905
    - from_impact: 7
      position_ref_m: 0.2
      velocity_ref_mps: 5.886
initial:
  throw: {position_m: 0.3, velocity_mps: 6}
stop:
  impacts: 15
output:
  directory: out/ball-deadbeat-figure-4-3
  write: [impacts, summary, figures]
