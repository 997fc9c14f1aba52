, Fig. 7.1's reference schedule tracked by the blind mirror law on Wiper, with
# a controller that believes e = 0.65 while the puck has 0.7, and a realistic
# accelerometer.
plant:
  kind: wiper
  backend: map
  theta_deg: 40
  restitution: 0.7
  arm_min_deg: -25
  arm_max_deg: 25.5
sensor:
  latency_s: 0.002
  jitt0er_s: 0.001
  miss_probability: 0.01
  false_rate_hz: 0.05
controller:
  name: wiper_mirror
  restitution_estimate: 0.65
reference:
  preset: figure-7.1
  half_period_s: 0.9090909090909091
initial:
  throw:
    position_m: [0.05, 0.8]
    velocity_mps: [0.2, -0.1]
stop:
  duration_s: 120
  impacts: 150
