# Chapter 7's closed loop as the lab ran it (thesis Section 7.3.1): on the
# physics plant, with the impact times heard by accelerometers on the arms
# rather than given by the simulation. The closed loop of
# wiper_chapter7_closed_loop.yaml (the controller (7.3)-(7.8), the Fig. 7.1
# reference), on the heavy arms of scripts/reproduce.sh 7.1 (4 kg, 20 N m),
# with the restitution the controller needs believed (0.663: the arms'
# recoil lowers the realised e from 0.7).
#
# The sensor listens to each arm's angular acceleration less what its motor
# and weight gave it, once per physics step; 0.3 rad/s^2 is just under half
# the kick of a 0.05 m/s impact 0.3 m from the pivot of these arms.
#
# Expect: completed, 130 true impacts, each heard once, 1-2 ms after it (the
# kick shows in the step after the one holding the impact); the flights as
# with the contact-event sensor to within that delay (docs/reproductions.md).
include: wiper_chapter7_closed_loop.yaml
name: wiper-chapter7-accelerometer
plant:
  backend: physics
  arm_mass_kg: 4
motors:
  torque_limit_nm: 20
sensor:
  kind: accelerometer
  threshold_radps2: 0.3
controller:
  restitution_estimate: 0.663
output:
  directory: out/wiper-chapter7-accelerometer
  write: [impacts, detections, summary, figures]
