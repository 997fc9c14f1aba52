# The phase-locked sinusoid of docs/controllers.md as a plugin, on the exact
# ball (g = 9.81, e = 0.5), thrown from the paddle 3% faster than the
# period-one orbit's v* = pi g / omega: the flights settle on 2 pi / omega.
#
#   WIPER_PLUGIN_PATH=<where libphase_locked_sinusoid.so is> wiper run phase_locked_sinusoid.yaml
name: phase-locked-sinusoid
plant:
  kind: ball
  backend: exact
  restitution: 0.5
  arm_min_m: -1
  arm_max_m: 1
controller:
  plugin: phase_locked_sinusoid
  parameters:
    amplitude_m: 0.029430        # Gamma = 1.2: A = 1.2 g / omega^2
    omega_radps: 20
    target_phase_rad: 0.5102   # phi* of the period-one orbit: cos phi* = (1-e) pi g / ((1+e) A omega^2)
    gain: 2
initial:
  throw: {position_m: 0, velocity_mps: 1.5876}   # 1.03 pi g / omega
stop:
  impacts: 150
output:
  write: [impacts, summary]
