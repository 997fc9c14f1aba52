include: bases/good_wiper.yaml
plant:
  restitutoin: 0.6
