plant: {kind: wiper, backend: map}
controller: {name: sinusoidal}
stop: {impacts: 10}
