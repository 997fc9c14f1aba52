include: bases/good_wiper.yaml
controller:
  parameters:
    phase_rad: at_impact
