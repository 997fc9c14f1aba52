include: bases/good_ball.yaml
plant:
  theta_deg: 40
