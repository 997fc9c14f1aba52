# The built-in twin of deadbeat.yaml: the same plant, sensor, seed and throw,
# driven by wiper's own deadbeat controller (gamma_dyn (4.21), the Python law's
# default) instead of the Python law. The two runs' impacts agree to the last
# bit (tests/cli/run_python_test.cc).
name: deadbeat-builtin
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
  name: deadbeat
  restitution_estimate: 0.7
  parameters:
    gamma_mps2: gamma_dyn
reference:
  segments:
    - from_impact: 1
      position_ref_m: 0
      velocity_ref_mps: 4.905
initial:
  throw: {position_m: 0.3, velocity_mps: 6}
stop:
  impacts: 200
output:
  directory: out/deadbeat-builtin
  write: [impacts, summary]
