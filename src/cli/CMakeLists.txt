# The wiper program: the only place that sees every library.
add_executable(wiper
  main.cc
)
target_link_libraries(wiper PRIVATE wiper_analytic CLI11::CLI11 nlohmann_json::nlohmann_json)
wiper_configure_target(wiper)
