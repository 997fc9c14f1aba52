include: bases/good_wiper.yaml
initial:
  orbit: {n: 1}
