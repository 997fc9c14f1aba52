# wiper_figures: the closed-loop figures of Chapters 4 and 7 (Figs. 4.5 and
# 7.1), each a family of closed loops on the analytic plants.
file(GLOB figures_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_figures ${figures_sources})
target_link_libraries(wiper_figures PUBLIC wiper_closed_loop wiper_analytic wiper_controllers wiper_sensors)
wiper_configure_target(wiper_figures)
wiper_include_root(wiper_figures PUBLIC)
