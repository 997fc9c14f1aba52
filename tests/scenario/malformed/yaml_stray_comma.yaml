, Fig. 7.1 reference schedule, a comment that lost its #
plant:
  kind: wiper
