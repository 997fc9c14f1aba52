include: bases/good_wiper.yaml
reference:
  preset: figure-7.1
  half_period_s: 0.9
