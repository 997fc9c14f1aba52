include: bases/good_wiper.yaml
plant:
  restitution: 1.2
