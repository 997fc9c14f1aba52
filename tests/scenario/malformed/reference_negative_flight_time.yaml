include: bases/good_ball.yaml
controller:
  name: deadbeat_integral
reference:
  segments:
    - from_impact: 1
      flight_times_s: [0.5, -0.5]
