# The physics plant against the analytic models on Section 6.5's period-one
# orbit (docs/compare.md): the ideal physics mode (arms of infinite mass on
# their commands, Newton's law (5.2), no friction), the machine's geometry
# (theta 40 deg, pivots 10 cm apart, 3 cm puck, 0.6 m arms), the sinusoid
# (6.62) at omega = 2 pi rad/s and A = 3 deg with e = 0.95, so that the orbit
# exists down to A = 1 deg (--set controller.parameters.amplitude_deg=1) and
# meets the arms 0.25 m from the pivots. Started 1% off the orbit.
#
# Expect (wiper compare): one-step errors against the exact planar model near
# 1e-13 (relative); against the map B~, 1e-3 to 1e-2; physics and exact-planar
# eigenvalues equal to 6 digits, beside the map's.
name: compare-period-one-ideal
seed: 1
plant:
  kind: wiper
  backend: physics
  physics_mode: ideal
  theta_deg: 40
  incline_deg: 15
  restitution: 0.95
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 3
    omega_radps: 6.283185307179586
    m: 1
initial:
  orbit: {n: 1, m: 1, perturbation: 0.01}
stop:
  impacts: 200
output:
  directory: out/compare-period-one-ideal
  write: [impacts, summary, figures]
