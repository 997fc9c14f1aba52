name: sensor-faults
seed: 7
plant: {kind: wiper, backend: map, theta_deg: 40, restitution: 0.5}
sensor: {latency_s: 0.002, jitter_s: 0.001, miss_probability: 0.05, false_rate_hz: 0.05, late_probability: 0.02, late_delay_s: 0.05}
controller: {name: sinusoidal, parameters: {amplitude_deg: 12, omega_radps: 4.0734, m: 1}}
initial: {orbit: {n: 1, m: 1, perturbation: 0.02}}
stop: {impacts: 300, duration_s: 600}
output: {directory: "out/sensor faults", write: [impacts, detections, summary]}
