# The blind mirror law (4.16) written as a plugin (blind_mirror.cc), on the
# exact ball (e = 0.7) thrown from 0.3 m, as scenarios/ball_blind_mirror.yaml
# runs the built-in: it brings the ball to the reference energy, flights of
# 2 v_ref / g = 1 s.
#
#   WIPER_PLUGIN_PATH=<where libblind_mirror.so is> wiper run blind_mirror.yaml
name: user-blind-mirror
seed: 1
plant:
  kind: ball
  backend: exact
  restitution: 0.7
  arm_min_m: -1
  arm_max_m: 1
controller:
  plugin: blind_mirror
  parameters:
    kappa1: 0.025
    velocity_ref_mps: 4.905
initial:
  throw: {position_m: 0.3, velocity_mps: 0}
stop:
  impacts: 60
output:
  write: [impacts, summary]
