# The wiper program: the only place that sees every library.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(wiper ${cli_sources})
target_link_libraries(wiper PRIVATE wiper_analytic wiper_report wiper_controllers wiper_closed_loop wiper_figures wiper_scenario wiper_physics wiper_runner wiper_render wiper_sweep wiper_compare wiper_html_report CLI11::CLI11
                      nlohmann_json::nlohmann_json)
wiper_configure_target(wiper)
wiper_include_root(wiper PRIVATE)
# build/wiper: the path the README's commands use.
set_target_properties(wiper PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The plugin host the program starts, found next to it (controllers/plugin_host.h).
add_dependencies(wiper wiper-plugin-host)
