name: plugin
plant: {kind: wiper, backend: map}
controller: {plugin: ./libexample_plugin.so, parameters: {amplitude: "0.1", omega_radps: "3"}}
initial: {puck: {x_m: 0, y_m: 0.4, vx_mps: 0, vy_mps: 0}}
stop: {impacts: 10}
