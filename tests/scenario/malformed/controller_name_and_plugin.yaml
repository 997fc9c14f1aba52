include: bases/good_wiper.yaml
controller:
  plugin: libmine.so
