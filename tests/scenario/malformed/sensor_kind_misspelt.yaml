include: bases/good_wiper.yaml
sensor:
  kind: accelerometre
