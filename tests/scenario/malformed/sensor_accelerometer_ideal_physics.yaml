# Ideal-mode arms follow their commands whatever hits them: nothing to hear.
include: bases/good_wiper.yaml
plant:
  backend: physics
  physics_mode: ideal
sensor:
  kind: accelerometer
  threshold_radps2: 0.5
