# CSV tables, figures, files and the progress bar (src/report).
file(GLOB report_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${report_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(report_${stem} LABEL unit SOURCES ${source} LIBS wiper_report)
endforeach()
