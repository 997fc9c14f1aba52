include: bases/good_wiper.yaml
initial:
  throw: ~
  orbit: {n: 2, m: 3}
