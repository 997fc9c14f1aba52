# Chapter 6's open-loop period-one orbit on Wiper's exact planar model,
# driven by the Python law of period_one_sinusoid.py: the sinusoid (6.62)
# with the impact phase (6.58), at theta = 40 deg, e = 0.5, the frequency set
# so that the impacts happen 0.175 m from the vertex (6.57) (flights of
# pi/omega = 0.386 s), the pivots together (the puck cannot fall between the
# arms), started 2% off the orbit.
#
#   wiper run examples/python/period_one_sinusoid.yaml
#
# Expect: completed, 200 impacts, the same as period_one_sinusoid_builtin.yaml's.
name: period-one-sinusoid
seed: 1
plant:
  kind: wiper
  backend: exact-planar
  theta_deg: 40
  incline_deg: 15
  restitution: 0.5
  pivot_separation_m: 0
controller:
  python: period_one_sinusoid.py  # relative to this file
  parameters:
    amplitude_deg: 12
    omega_radps: 8.1468
    m: 1
initial:
  orbit: {n: 1, m: 1, perturbation: 0.02}
stop:
  impacts: 200
output:
  directory: out/period-one-sinusoid
  write: [impacts, detections, summary]
