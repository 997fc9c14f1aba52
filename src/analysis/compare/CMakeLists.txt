# wiper_compare: the physics plant against the analytic maps, impact by impact
# (docs/compare.md): one-step predictions from each physics impact state by the
# exact planar model and by the map B~ (6.60), the steady state against the
# orbit's fixed point, and the return map's Jacobian estimated from the physics.
file(GLOB compare_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_compare ${compare_sources})
target_link_libraries(wiper_compare PUBLIC wiper_runner wiper_physics wiper_analytic wiper_report
                      wiper_closed_loop wiper_controllers wiper_sensors wiper_scenario nlohmann_json::nlohmann_json)
wiper_configure_target(wiper_compare)
wiper_include_root(wiper_compare PUBLIC)
