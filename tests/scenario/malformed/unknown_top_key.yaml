include: bases/good_wiper.yaml
controler:
  name: sinusoidal
