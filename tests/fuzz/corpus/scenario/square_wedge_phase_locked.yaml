# Section 7.2: the square wedge with edges sliding along their normals is two
# bouncing balls, one per edge, each under g / sqrt(2). Each edge runs the
# integral deadbeat law on its own axis, and the two are held at a phase shift
# Phi* = 0.7 pi (7.1): a period-two orbit of the planar juggler (Phi* = pi
# would be the period-one). Thrown from 0.4 m above the vertex.
#
# Expect: completed, 400 impacts; each edge's impacts 0.9 s apart, the left
# edge's 0.7 pi / (2 pi) * 0.9 = 0.315 s after the right edge's.
name: square-wedge-phase-locked
seed: 1
plant:
  kind: square-wedge
  backend: exact
  incline_deg: 15
  restitution: 0.8
controller:
  name: square_wedge_phase
  parameters: {phase_shift_rad: 2.199114857512855, gamma_mps2: gamma_dyn}
reference:
  segments:
    - from_impact: 1
      velocity_ref_mps: 1.2
      flight_times_s: [0.9]
initial:
  throw:
    position_m: [0, 0.4]
stop:
  impacts: 400
output:
  directory: out/square-wedge-phase-locked
  write: [impacts, summary, figures]
