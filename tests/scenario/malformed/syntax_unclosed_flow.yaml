plant:
  kind: wiper
  backend: [map
controller:
  name: sinusoidal
