# Wiper's first period-one orbit under sinusoidal rotational actuation on the
# rotational map B~ (6.60): Chapter 7's operating point (theta 40 deg, A 9 deg,
# omega 1.1 pi rad/s, e 0.7, table tilted 15 deg), started 1% off the orbit.
name: wiper-period-one
description: Chapter 7's operating point on the map B~
seed: 7
plant:
  kind: wiper
  backend: map
  theta_deg: 40
  incline_deg: 15
  restitution: 0.7
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 9
    omega_radps: 3.4557519189487724
    m: 1
initial:
  orbit: {n: 1, m: 1, perturbation: 0.01}
stop:
  impacts: 200
output:
  write: [impacts, summary, figures]
