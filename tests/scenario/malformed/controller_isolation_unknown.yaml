include: bases/good_wiper.yaml
controller:
  name: ~
  plugin: ../CMakeLists.txt
  isolation: in_process
