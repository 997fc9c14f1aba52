include: bases/good_wiper.yaml
stop:
  duration_s: -5
