# Chapter 6's open-loop period-one orbit on the physics plant (Bullet): the
# sinusoidal actuation (6.62) with the phase (6.58), theta = 40 deg,
# A = 9 deg, omega = 1.1 pi rad/s, e = 0.7, on the 15 deg table. The puck is
# thrown across the top of the wedge, 9 cm below and 13 % slower than the
# orbit's apex; the orbit attracts it without any feedback.
#
# Full mode: 4 kg arms on motorised hinges (20 N m), restitution 0.7 and
# Coulomb friction 0.3 at the contacts, so the puck spins. Lighter arms recoil
# too much: a 1 kg arm meets the puck 0.92 m out as a 0.57 kg mass and the
# realised restitution falls to 0.56, below the 9 deg orbit's stable range
# (docs/physics.md). The ghost in the recording is the exact planar model
# (rigid arms, no friction) driven by the same commands.
# Expect: stabilised, flights pi / omega = 0.909 s to 0.5 % from about impact
# 20, impacts about 0.92 m from the pivots.
name: wiper-period-one-physics
seed: 1
plant:
  kind: wiper
  backend: physics
  physics_mode: full
  friction: 0.3
  arm_mass_kg: 4
  theta_deg: 40
  incline_deg: 15
  restitution: 0.7
  arm_length_m: 1.2
motors:
  torque_limit_nm: 20
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 9
    omega_radps: 3.4557519189487724
initial:
  throw: {position_m: [0, 0.9], velocity_mps: [-1.2, 0.2], time_s: 0.72}
stop:
  duration_s: 60
output:
  directory: out/wiper-period-one-physics
  write: [impacts, detections, trajectory, summary, figures]
  frame_rate_hz: 30
