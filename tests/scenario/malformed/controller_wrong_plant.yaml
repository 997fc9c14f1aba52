include: bases/good_wiper.yaml
controller:
  name: deadbeat
