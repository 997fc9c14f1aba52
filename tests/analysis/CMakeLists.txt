# Tests of the analyses: sweep/ and compare/.
add_subdirectory(sweep)
add_subdirectory(compare)

# The closed-loop figures 4.5 and 7.1.
file(GLOB figure_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/figures/*_test.cc)
foreach(source ${figure_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(figures_${stem} LABEL unit SOURCES ${source} LIBS wiper_figures wiper_report)
endforeach()
