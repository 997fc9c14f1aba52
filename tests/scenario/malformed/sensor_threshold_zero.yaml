include: bases/good_wiper.yaml
plant:
  backend: physics
sensor:
  kind: accelerometer
  threshold_radps2: 0
