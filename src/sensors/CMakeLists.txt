# wiper_sensors: models of the impact sensors. Depends on wiper_core only.
file(GLOB sensor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_sensors ${sensor_sources})
target_link_libraries(wiper_sensors PUBLIC wiper_core wiper_plant)
wiper_configure_target(wiper_sensors)
wiper_include_root(wiper_sensors PUBLIC)
