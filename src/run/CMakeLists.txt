# wiper_run: the closed loop and (later) the recorder. Sees plants, sensors and
# controllers through their interfaces.
file(GLOB run_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_run ${run_sources})
target_link_libraries(wiper_run PUBLIC wiper_core wiper_plant wiper_controllers wiper_sensors wiper_analytic)
wiper_configure_target(wiper_run)
wiper_include_root(wiper_run PUBLIC)
