include: bases/good_ball.yaml
reference:
  segments:
    - from_impact: 50
      velocity_ref_mps: 2.5
    - from_impact: 30
      velocity_ref_mps: 3
