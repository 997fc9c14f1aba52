# Chapter 7's conclusion, tested: "sustained stabilization in the lab required
# a proper (negative) tuning of the impact acceleration and could never be
# achieved with positive acceleration". wiper_feedback (7.3)-(7.8) tracks the
# period-one pattern (flights pi/omega) on the map B~ (6.60), its closed loop
# on the decelerating branch of (7.8) (impact_acceleration_sign -1, the
# thesis's law) or on the accelerating one (+1: the same impact rate, the
# opposite acceleration), against a uniform impact-time jitter from 0 to
# 40 ms, 10 seeds each, started 5% off the orbit. 1000 impacts per cell; a
# lost puck ends the cell (`lost`, with the impacts it lasted).
# (The believed e is the true one: 0.05 off, the observer never synchronises
# and the arms stay on the open-loop sinusoid, which tells nothing about (7.8).)
#
#   build/wiper sweep sweeps/wiper_impact_acceleration.yaml   # 140 cells, about a minute
name: wiper-impact-acceleration
base: ../scenarios/wiper_chapter7_closed_loop.yaml
grid:
  controller.parameters.impact_acceleration_sign: [-1, 1]
  sensor.jitter_s: [0, 0.001, 0.002, 0.005, 0.01, 0.02, 0.04]
  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
set:
  reference.preset: ~
  reference.half_period_s: ~
  reference.segments: [{from_impact: 1, flight_times_s: [0.9090909090909091]}]
  initial.orbit.perturbation: 0.05
  stop.impacts: 1000
map:
  x: sensor.jitter_s
  y: controller.parameters.impact_acceleration_sign
