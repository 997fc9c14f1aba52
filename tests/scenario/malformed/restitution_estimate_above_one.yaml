include: bases/good_wiper.yaml
controller:
  restitution_estimate: 1.1
