# The blind deadbeat law (4.15) of Chapter 4 on the exact bouncing ball, driven
# by the Python law of deadbeat.py: a feedback law that sees only the measured
# impact times (4.14). The ball, whose true e is 0.6 while the law believes
# 0.7, is thrown from 0.3 m at 6 m/s; the impact sensor is 0 to 2 ms late,
# misses 5 % of the impacts and makes a spurious detection every 20 s on
# average, so the law acquires, tracks, rejects and assumes impacts.
#
#   wiper run examples/python/deadbeat.yaml
#
# Expect: completed, 200 impacts; the last 50 flights 0.90 s on average (the
# reference 2 v_rho / g is 1 s) and the impacts 0.11 m below s_rho: the law's
# wrong e leaves a static error (4.18), and each missed impact a disturbance.
# The same impacts as deadbeat_builtin.yaml's.
name: deadbeat
seed: 1
plant:
  kind: ball
  backend: exact
  restitution: 0.6
  arm_min_m: -1
  arm_max_m: 1
sensor:
  jitter_s: 0.002
  miss_probability: 0.05
  false_rate_hz: 0.05
controller:
  python: deadbeat.py  # relative to this file
  restitution_estimate: 0.7
  parameters:
    position_ref_m: 0
    velocity_ref_mps: 4.905
initial:
  throw: {position_m: 0.3, velocity_mps: 6}
stop:
  impacts: 200
output:
  directory: out/deadbeat
  write: [impacts, summary]
