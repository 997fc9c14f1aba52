# The comparison of the physics plant with the analytic maps (src/analysis/compare).
file(GLOB compare_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${compare_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(compare_${stem} LABEL unit SOURCES ${source} LIBS wiper_compare)
endforeach()
# The bundled scenarios, for the tests that load them.
target_compile_definitions(compare_compare_setup_test PRIVATE WIPER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
