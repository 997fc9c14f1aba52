# A key of the accelerometer on the (default) contact sensor.
include: bases/good_wiper.yaml
sensor:
  latency_s: 0.002
  threshold_radps2: 0.5
