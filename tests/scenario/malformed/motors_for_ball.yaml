include: bases/good_ball.yaml
motors:
  torque_limit_nm: 2
