include: bases/good_wiper.yaml
controller:
  name: wiper_mirror
  parameters: ~
reference:
  preset: figure-7.1
  half_period_s: 0.9
  segments:
    - from_impact: 1
      flight_times_s: [0.9]
