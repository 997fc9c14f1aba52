include: bases/good_wiper.yaml
plant:
  puck_mass_kg: -0.1
