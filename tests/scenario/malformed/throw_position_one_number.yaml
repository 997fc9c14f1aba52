include: bases/good_wiper.yaml
initial:
  throw:
    position_m: [0.5]
