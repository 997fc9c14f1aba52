# wiper_sweep: parameter grids over scenario keys, each cell one scenario run
# in its own process, written as it finishes (resumable, shardable), merged
# into sweep.csv and drawn as stability maps over the analytic regions.
file(GLOB sweep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_sweep ${sweep_sources})
target_link_libraries(wiper_sweep PUBLIC wiper_runner wiper_scenario wiper_report wiper_analytic
                      nlohmann_json::nlohmann_json)
wiper_configure_target(wiper_sweep)
wiper_include_root(wiper_sweep PUBLIC)
