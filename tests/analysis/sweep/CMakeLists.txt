# The sweep library (unit), the wiper sweep command and its GNU parallel
# recipe and a small period-two map (e2e), and the bundled sweeps of Figs. 6.5,
# 6.6 and 6.8 against their analytic regions (long).
set(sweep_e2e_tests sweep_cli_test gnu_parallel_test period_two_sweep_test refined_sweep_cli_test)
set(sweep_long_tests fig_6_5_physics_test fig_6_6_6_8_sweeps_test refined_fig_6_5_map_test)
file(GLOB sweep_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${sweep_tests})
  get_filename_component(stem ${source} NAME_WE)
  if(stem IN_LIST sweep_e2e_tests OR stem IN_LIST sweep_long_tests)
    set(label e2e)
    if(stem IN_LIST sweep_long_tests)
      set(label long)
    endif()
    wiper_add_test(sweep_${stem} LABEL ${label} SOURCES ${source} LIBS nlohmann_json::nlohmann_json)
    target_compile_definitions(sweep_${stem} PRIVATE
      WIPER_EXECUTABLE="$<TARGET_FILE:wiper>"
      WIPER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(sweep_${stem} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    add_dependencies(sweep_${stem} wiper)
  else()
    wiper_add_test(sweep_${stem} LABEL unit SOURCES ${source} LIBS wiper_sweep)
  endif()
endforeach()
