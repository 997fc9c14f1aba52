# wiper_runner: one scenario run end to end (plant, controller, sensor, loop,
# recording) and its run directory. Used by the CLI's run, sweep and compare.
file(GLOB runner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_runner ${runner_sources})
target_link_libraries(wiper_runner PUBLIC wiper_core wiper_plant wiper_scenario wiper_closed_loop wiper_report wiper_physics
                      wiper_analytic wiper_controllers wiper_sensors nlohmann_json::nlohmann_json)
wiper_configure_target(wiper_runner)
wiper_include_root(wiper_runner PUBLIC)
