# A base scenario for include tests.
plant:
  kind: wiper
  backend: map
  theta_deg: 40
  restitution: 0.7
sensor:
  latency_s: 0.002
controller:
  name: sinusoidal
  parameters:
    amplitude_deg: 9
    omega_radps: 3.4557519189487724
initial:
  throw:
    position_m: [0, 0.5]
stop:
  impacts: 100
