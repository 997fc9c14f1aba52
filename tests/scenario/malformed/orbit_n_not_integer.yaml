include: bases/good_wiper.yaml
initial:
  throw: ~
  orbit: {n: 1.5}
