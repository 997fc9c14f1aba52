# Section 7.2: the square wedge's edges as two blind integral deadbeat balls,
# the left lagging the right by Phi* = pi.
plant:
  kind: square-wedge
  backend: exact
  incline_deg: 15
  restitution: 0.8
  puck_radius_m: 0.02
controller:
  name: square_wedge_phase
  parameters: {phase_shift_rad: 3.141592653589793, gamma_mps2: gamma_dyn}
reference:
  segments:
    - from_impact: 1
      velocity_ref_mps: 1.2
      flight_times_s: [0.9]
initial:
  throw:
    position_m: [0, 0.4]
stop:
  impacts: 500
output:
  directory: out/square
  write: [impacts, detections, trajectory]
  frame_rate_hz: 60
