include: no_such_base.yaml
plant:
  restitution: 0.5
