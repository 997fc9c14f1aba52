include: bases/good_ball.yaml
controller:
  name: deadbeat_integral
