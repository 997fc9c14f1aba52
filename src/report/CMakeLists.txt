# wiper_report: output files for people and programs (CSV tables, gnuplot
# figures, files written atomically). Depends on wiper_core only.
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_report ${report_sources})
target_link_libraries(wiper_report PUBLIC wiper_core)
wiper_configure_target(wiper_report)
wiper_include_root(wiper_report PUBLIC)
