include: bases/good_wiper.yaml
plant:
  restitution: "0.6"
