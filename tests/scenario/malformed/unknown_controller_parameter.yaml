include: bases/good_wiper.yaml
controller:
  parameters:
    omega_radp: 3
