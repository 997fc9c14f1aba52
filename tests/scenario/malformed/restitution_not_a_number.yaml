include: bases/good_wiper.yaml
plant:
  restitution: high
