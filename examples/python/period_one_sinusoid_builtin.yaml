# The built-in twin of period_one_sinusoid.yaml: the same plant, sensor, seed
# and start, driven by wiper's own sinusoidal controller instead of the Python
# law. The two runs' impacts agree to the last bit (tests/cli/run_python_test.cc).
name: period-one-sinusoid-builtin
seed: 1
plant:
  kind: wiper
  backend: exact-planar
  theta_deg: 40
  incline_deg: 15
  restitution: 0.5
  pivot_separation_m: 0
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 12
    omega_radps: 8.1468
    m: 1
initial:
  orbit: {n: 1, m: 1, perturbation: 0.02}
stop:
  impacts: 200
output:
  directory: out/period-one-sinusoid-builtin
  write: [impacts, detections, summary]
