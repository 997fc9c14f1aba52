# Two levels: grandchild -> ../child.yaml -> base.yaml.
include: ../child.yaml
stop:
  impacts: 50
  duration_s: 10
