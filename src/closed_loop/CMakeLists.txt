# wiper_closed_loop: plant, sensor and controller stepped together at the
# control period. It sees the three only through their interfaces (the Plant,
# the impact sensor, the Controller): no model, no scenario.
file(GLOB closed_loop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_closed_loop ${closed_loop_sources})
target_link_libraries(wiper_closed_loop PUBLIC wiper_core wiper_plant wiper_controllers wiper_sensors)
wiper_configure_target(wiper_closed_loop)
wiper_include_root(wiper_closed_loop PUBLIC)
