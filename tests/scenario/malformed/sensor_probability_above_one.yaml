include: bases/good_wiper.yaml
sensor:
  miss_probability: 1.5
