include: bases/good_wiper.yaml
controller:
  isolation: process
