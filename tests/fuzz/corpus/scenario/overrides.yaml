#set plant.theta_deg=35
#set controller.parameters.kappa_fb=0.3
#set reference.segments[0].from_impact=1
name: overrides
plant: {kind: wiper, backend: map, theta_deg: 40, incline_deg: 15, restitution: 0.7}
controller:
  name: wiper_feedback
  parameters: {kappa_fb: 0.4, amplitude_deg: 9, omega_radps: 3.4557519189487724}
reference: {preset: figure-7.1, half_period_s: 0.9090909090909091}
initial: {orbit: {n: 1, m: 1, perturbation: 0}}
stop: {impacts: 130}
