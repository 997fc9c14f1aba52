# One test program per source file under test, each registered with a label:
#   unit  fast checks of one piece (default run)
#   e2e   the wiper program end to end (default run)
#   long  reproductions that take minutes (ctest -L long; excluded by default)
include(GoogleTest)
option(WIPER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)

function(wiper_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  wiper_configure_target(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB analytic_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/analytic/*_test.cc)
foreach(source ${analytic_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(analytic_${stem} LABEL unit SOURCES ${source} LIBS wiper_analytic)
endforeach()

add_subdirectory(plugins)
add_subdirectory(barrier)

file(GLOB controller_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/controllers/*_test.cc)
foreach(source ${controller_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(controllers_${stem} LABEL unit SOURCES ${source} LIBS wiper_controllers)
  target_compile_definitions(controllers_${stem} PRIVATE
    WIPER_EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>"
    WIPER_WRONG_VERSION_PLUGIN="$<TARGET_FILE:wrong_version_plugin>"
    WIPER_NO_ENTRY_PLUGIN="$<TARGET_FILE:no_entry_plugin>"
    WIPER_FAULTY_PLUGIN="$<TARGET_FILE:faulty_plugin>")
  add_dependencies(controllers_${stem} example_plugin wrong_version_plugin no_entry_plugin faulty_plugin)
endforeach()

file(GLOB sensor_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sensors/*_test.cc)
foreach(source ${sensor_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(sensors_${stem} LABEL unit SOURCES ${source} LIBS wiper_sensors)
endforeach()

# Closed loops: controllers on the analytic plants, through the sensors.
file(GLOB run_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run/*_test.cc)
foreach(source ${run_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(run_${stem} LABEL unit SOURCES ${source} LIBS wiper_run wiper_analytic wiper_report)
endforeach()

add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(physics)
add_subdirectory(scenario)
add_subdirectory(runner)
add_subdirectory(analysis)
add_subdirectory(render)
add_subdirectory(faults)
if(WIPER_FUZZ)
  add_subdirectory(fuzz)
endif()
