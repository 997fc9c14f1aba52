# Chapter 6's open-loop period-one orbit: the sensorless sinusoid (6.62) on
# the rotational map B~ at theta = 40 deg, e = 0.5, the frequency set so that
# the impacts happen 0.70 m from the vertex (6.57), the amplitude inside the
# stable interval of Fig. 6.5(a) at 40 deg (10.2 to 14.9 deg). Started 2% off
# the orbit.
#
# Expect: completed, 300 impacts; the flights settle on pi/omega = 0.7712 s,
# with a spread of a few microseconds over the last quarter (the jitter of the
# arms' 1 ms quadratic hold).
name: wiper-period-one-open-loop
seed: 1
plant:
  kind: wiper
  backend: map
  theta_deg: 40
  incline_deg: 15
  restitution: 0.5
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 12
    omega_radps: 4.0734
    m: 1
initial:
  orbit: {n: 1, m: 1, perturbation: 0.02}
stop:
  impacts: 300
output:
  directory: out/wiper-period-one-open-loop
  write: [impacts, summary, figures]
