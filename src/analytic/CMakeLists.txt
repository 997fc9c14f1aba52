# wiper_analytic: the thesis's analytic models (maps, exact event-driven models,
# fixed points, Jacobians, stability regions). Depends on wiper_core only.
file(GLOB analytic_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_analytic ${analytic_sources})
target_link_libraries(wiper_analytic PUBLIC wiper_core wiper_plant)
wiper_configure_target(wiper_analytic)
wiper_include_root(wiper_analytic PUBLIC)
