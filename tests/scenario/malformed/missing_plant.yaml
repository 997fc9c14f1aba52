controller:
  name: sinusoidal
initial:
  throw: {position_m: [0, 0.5]}
stop: {impacts: 10}
