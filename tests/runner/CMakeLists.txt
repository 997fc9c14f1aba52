# One scenario run end to end and its run directory.
file(GLOB runner_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${runner_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(runner_${stem} LABEL unit SOURCES ${source} LIBS wiper_runner)
  # The bundled scenarios, for the tests that run them.
  target_compile_definitions(runner_${stem} PRIVATE WIPER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endforeach()
