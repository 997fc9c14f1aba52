# A base whose own value is wrong: the error must name this file.
include: good_wiper.yaml
plant:
  restitution: -0.2
