include: bases/good_wiper.yaml
output:
  write: [impacts, vidoe]
