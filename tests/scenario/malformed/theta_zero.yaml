include: bases/good_wiper.yaml
plant:
  theta_deg: 0
