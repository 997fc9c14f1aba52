# wiper_html_report: `wiper report`, one offline report.html for a run, a
# compare or a sweep directory (docs/report.md). Reads the directories' files
# only; depends on wiper_report (atomic files) and nlohmann-json.
#
# The style sheet and the player script are their own files, compiled in as
# string constants; editing them re-runs this step.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report.css WIPER_REPORT_CSS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/player.js WIPER_PLAYER_JS)
foreach(asset WIPER_REPORT_CSS WIPER_PLAYER_JS)
  string(FIND "${${asset}}" ")wiper_asset\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${asset} holds the raw string's delimiter )wiper_asset\"")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/report.css ${CMAKE_CURRENT_SOURCE_DIR}/player.js)
configure_file(assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/assets.cc @ONLY)

file(GLOB html_report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_html_report ${html_report_sources} ${CMAKE_CURRENT_BINARY_DIR}/generated/assets.cc)
target_link_libraries(wiper_html_report PUBLIC wiper_report nlohmann_json::nlohmann_json)
wiper_configure_target(wiper_html_report)
wiper_include_root(wiper_html_report PUBLIC)
