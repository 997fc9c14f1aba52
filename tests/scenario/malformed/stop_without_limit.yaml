include: bases/good_wiper.yaml
stop:
  impacts: ~
