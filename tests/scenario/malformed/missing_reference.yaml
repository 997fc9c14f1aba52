include: bases/good_ball.yaml
reference: ~
