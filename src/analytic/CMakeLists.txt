# wiper_analytic: the thesis's analytic models (maps, exact event-driven models,
# fixed points, Jacobians, stability regions). Depends on wiper_core only.
add_library(wiper_analytic
  motion.cc
  root_finding.cc
  wedge_model.cc
  wedge_map.cc
)
target_link_libraries(wiper_analytic PUBLIC wiper_core)
wiper_configure_target(wiper_analytic)
