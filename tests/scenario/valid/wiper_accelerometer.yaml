# The lab's accelerometers on the physics plant's arms, with their own seed.
seed: 3
plant:
  kind: wiper
  backend: physics
  arm_mass_kg: 4
sensor:
  kind: accelerometer
  threshold_radps2: 0.4
  noise_radps2: 0.05
  latency_s: 0.001
  miss_probability: 0.02
  seed: 11
controller:
  name: sinusoidal
  parameters: {amplitude_deg: 9, omega_radps: 3.4557519189487724}
initial:
  throw: {position_m: [0, 0.9], velocity_mps: [-1.2, 0.2], time_s: 0.72}
stop:
  duration_s: 20
output:
  write: [impacts, detections, summary]
