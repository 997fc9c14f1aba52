include: bases/good_wiper.yaml
plant:
  backend: physics
  puck_radius_m: 0
