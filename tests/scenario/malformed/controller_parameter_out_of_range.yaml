include: bases/good_wiper.yaml
controller:
  parameters:
    omega_radps: 500
