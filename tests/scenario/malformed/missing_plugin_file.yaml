include: bases/good_wiper.yaml
controller:
  name: ~
  plugin: plugins/libmissing.so
