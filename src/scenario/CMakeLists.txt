# wiper_scenario: scenario files (docs/scenarios.md). Loads, merges, checks and
# types them; validates controller names and parameters against the registry
# of wiper_controllers, the sensor and the analytic models with their own
# validate(). It runs nothing.
find_package(yaml-cpp REQUIRED)
file(GLOB scenario_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_scenario ${scenario_sources})
# Debian's yaml-cpp 0.7 exports the target `yaml-cpp` (no namespace).
target_link_libraries(wiper_scenario
  PUBLIC wiper_core wiper_controllers wiper_sensors wiper_analytic
  PRIVATE yaml-cpp)
wiper_configure_target(wiper_scenario)
wiper_include_root(wiper_scenario PUBLIC)
