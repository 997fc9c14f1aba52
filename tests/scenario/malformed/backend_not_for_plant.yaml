include: bases/good_ball.yaml
plant:
  backend: exact-planar
