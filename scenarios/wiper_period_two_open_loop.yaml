# Chapter 6's period-two orbit, the "shower" (Section 6.6.2, Fig. 6.8): the
# (n = 2, m = 1) orbit under the sensorless sinusoid (6.62) at the lab's
# point, A = 7.45 deg and theta = 43 deg, e = 0.5, on the rotational map B~
# (6.60). omega = 6.4 rad/s puts the impacts 0.80 m from the vertex (the
# orbit's shape does not depend on omega, only its size: (6.51)). The arms'
# phases are the orbit's impact phases (6.53), as
#   wiper analytic fixed-point --n 2 --m 1 --amplitude-deg 7.45 --theta-deg 43 --e 0.5 --omega 6.4
# prints them. The puck starts 1% off the orbit.
#
# Expect: stabilised; flights alternate 0.574 s (right to left) and 1.389 s
# (left to right), rho = 1.17, both within 2e-5 s of (6.44)/(6.37), impacts
# 0.796 m from the vertex; the map's spectral radius is 0.774 per two impacts.
# (The arms hold each 1 ms command as a quadratic, which leaves flights
# spread by a few microseconds.)
# A = 7.45 deg is only 0.006 deg above the orbit's minimum amplitude
# (7.444 deg): the lab's point sits at the edge of existence.
name: wiper-period-two-open-loop
seed: 1
plant:
  kind: wiper
  backend: map
  theta_deg: 43
  incline_deg: 15
  restitution: 0.5
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 7.45
    omega_radps: 6.4
    phase_right_deg: 2.337965995178639
    phase_left_deg: -147.08367558505617
  restitution_estimate: 0.5
initial:
  orbit: {n: 2, m: 1, perturbation: 0.01}
stop:
  impacts: 300
output:
  directory: out/wiper-period-two-open-loop
  write: [impacts, summary, figures]
