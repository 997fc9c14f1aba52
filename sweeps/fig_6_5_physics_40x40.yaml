# sweeps/fig_6_5_physics.yaml on a 40 x 40 grid (1600 cells of up to 100
# impacts): the throughput figure of docs/performance.md.
#
#   time build/wiper sweep sweeps/fig_6_5_physics_40x40.yaml --jobs 2
name: fig-6-5-physics-40x40
base: fig_6_5_physics_base.yaml
grid:
  plant.theta_deg: {from: 20, to: 60, count: 40}
  controller.parameters.amplitude_deg: {from: 2, to: 20, count: 40}
derive:
  omega_for_impact_distance_m: 0.7
  throw_at_orbit_apex: true
map:
  analytic: period-one
