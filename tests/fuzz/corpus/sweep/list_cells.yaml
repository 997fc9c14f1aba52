name: list-cells
description: explicit cells with maps and sequences
base: ../scenarios/wiper_chapter7_closed_loop.yaml
list:
  - {plant.theta_deg: 35, controller.parameters.kappa_fb: 0.3}
  - {plant.theta_deg: 45, initial.throw.position_m: [0, 0.5], controller.parameters: {kappa_fb: 0.2}}
  - {sensor.miss_probability: "0.05", description: "quoted, with: colons"}
set:
  stop.impacts: 200
map: {x: plant.theta_deg, y: controller.parameters.kappa_fb}
output: {directory: out/sweeps/list}
