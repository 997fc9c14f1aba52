include: bases/good_wiper.yaml
plant:
  kind: wipper
