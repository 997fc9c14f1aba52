# Chapter 7's closed loop on the rotational map B~ (Fig. 7.1): the controller
# of (7.3)-(7.8), which sees only impact times and its own arms, tracks the
# reference flight times pi/omega = 0.909 s until impact 50, then 0.9/1.1 of
# it until 90, then 0.8/1.2. theta = 40 deg, A = 9 deg, omega = 1.1 pi rad/s,
# kappa_FB = 0.4, e = 0.7, table tilted 15 deg; the puck starts on the
# open-loop orbit and the loop closes after 10 impacts.
#
# Expect: completed, 130 impacts; the period-one flights within 1 ms of
# 0.909 s; the period-two flights only part of the way to their references
# (about half the reference's spread: the controller keeps the period-one
# S_dot* and R* in (7.8), as the thesis explains).
name: wiper-chapter7-closed-loop
seed: 1
plant:
  kind: wiper
  backend: map
  theta_deg: 40
  incline_deg: 15
  restitution: 0.7
controller:
  name: wiper_feedback
  parameters:
    kappa_fb: 0.4
    amplitude_deg: 9
    omega_radps: 3.4557519189487724
reference:
  preset: figure-7.1
  half_period_s: 0.9090909090909091
initial:
  orbit: {n: 1, m: 1, perturbation: 0}
stop:
  impacts: 130
output:
  directory: out/wiper-chapter7-closed-loop
  write: [impacts, summary, figures]
