# The accelerometer hears the arms' motion, which the map does not simulate.
include: bases/good_wiper.yaml
sensor:
  kind: accelerometer
