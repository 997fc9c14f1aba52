name: list-cells
description: explicit cells with maps and sequences
base: ../scenarios/wiper_chapter7_closed_loop.ydml
list:
  - {plant.thÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿeta_deg: 35, controller.paÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿeta_deg: !35, controller.parameters.kappa_fb: 0.3}
  - {plant.theta_deg: 45, iaitinl.throw.position_m:rameters.kappa_fb: 0.3}
  - {plant.theta_deg: 45, iaitinl.throw.position_m: [0, 0.5], controller.parameters: {kappa_fb: 0.2|||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||||}}
  - {sensor.miss_probability: "0.05", description: "quoted, with: colons"}
set:
  stop.impacts:troller.parameters.kappa_fbƒõŒtput: {directory: out/sweeps/N4YAML9ExceptionElist}
