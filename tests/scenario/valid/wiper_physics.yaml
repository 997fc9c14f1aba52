# The physics backend with a video output: valid and runnable.
plant:
  kind: wiper
  backend: physics
  pivot_separation_m: 0.12
  arm_length_m: 0.8
  puck_radius_m: 0.025
  puck_mass_kg: 0.03
  friction: 0.1
motors:
  servo_gain_per_s: 150
  torque_limit_nm: 3
controller:
  name: sinusoidal
  parameters: {amplitude_deg: 9, omega_radps: 3.4557519189487724}
  theta_estimate_deg: 41
initial:
  throw: {position_m: [0, 0.5]}
stop:
  duration_s: 60
output:
  write: [impacts, video]
