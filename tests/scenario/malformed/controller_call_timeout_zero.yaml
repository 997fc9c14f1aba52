include: bases/good_wiper.yaml
controller:
  name: ~
  plugin: ../CMakeLists.txt
  call_timeout_s: 0
