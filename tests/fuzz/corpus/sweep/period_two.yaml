name: period.two_grid
base: /abs/base.yaml
grid:
  plant.restitution: [0.3, 0.5, 0.7]
  controller.parameters.amplitude_deg: {from: 2, to: 20, count: 10}
  seed: {from: 1, to: 3, count: 3}
derive: {omega_for_impact_distance_m: 0.7, throw_at_orbit_apex: true, throw_speed_scale: 1.02}
map: {analytic: period-two, n: 3, m: 1, orbit_tolerance: 0.02}
