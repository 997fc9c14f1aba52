plant:
  backend: map
  theta_deg: 40
controller:
  name: sinusoidal
