# One test program per source file under test, each registered with a label:
#   unit  fast checks of one piece (default run)
#   e2e   the wiper program end to end (default run)
#   long  reproductions that take minutes (ctest -L long; excluded by default)
#   cluster  sweeps through a one-node Slurm started on this machine (ctest -L cluster)
include(GoogleTest)
option(WIPER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)

function(wiper_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  wiper_configure_target(${name})
  # A test that runs a plugin in its own process finds the C plugin host here
  # (its executable is not next to the test's: controllers/plugin_host.h).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL}
                       ENVIRONMENT WIPER_PLUGIN_HOST=${PROJECT_BINARY_DIR}/wiper-plugin-host)
  add_dependencies(${name} wiper-plugin-host)
endfunction()

# A target that runs the wiper program: it knows the program's path and the
# source tree (WIPER_EXECUTABLE, WIPER_SOURCE_DIR), includes the shared test
# helpers of tests/, and is built after the program.
function(wiper_use_program target)
  target_compile_definitions(${target} PRIVATE
    WIPER_EXECUTABLE="$<TARGET_FILE:wiper>"
    WIPER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(${target} wiper)
endfunction()

function(wiper_add_program_test name)
  wiper_add_test(${name} ${ARGN})
  wiper_use_program(${name})
endfunction()

# One test program per *_test.cc of the current folder (or FOLDER below it),
# named PREFIX_<stem>, labelled LABEL and linked with LIBS, each with the
# compile DEFINITIONS and built after DEPENDS; stems in EXCLUDE are left to
# the caller. PROGRAM: each is a test of the wiper program
# (wiper_add_program_test).
function(wiper_add_test_folder)
  cmake_parse_arguments(ARG "PROGRAM" "FOLDER;PREFIX;LABEL" "LIBS;DEFINITIONS;DEPENDS;EXCLUDE" ${ARGN})
  set(folder ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARG_FOLDER)
    set(folder ${folder}/${ARG_FOLDER})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_test.cc)
  foreach(source ${sources})
    get_filename_component(stem ${source} NAME_WE)
    if(stem IN_LIST ARG_EXCLUDE)
      continue()
    endif()
    set(name ${ARG_PREFIX}_${stem})
    if(ARG_PROGRAM)
      wiper_add_program_test(${name} LABEL ${ARG_LABEL} SOURCES ${source} LIBS ${ARG_LIBS})
    else()
      wiper_add_test(${name} LABEL ${ARG_LABEL} SOURCES ${source} LIBS ${ARG_LIBS})
    endif()
    if(ARG_DEFINITIONS)
      target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
    endif()
    if(ARG_DEPENDS)
      add_dependencies(${name} ${ARG_DEPENDS})
    endif()
  endforeach()
endfunction()

add_subdirectory(plugins)
set(wiper_malformed_plugins "")
set(wiper_malformed_plugin_definitions "")
foreach(malformation RANGE 1 8)
  list(APPEND wiper_malformed_plugins malformed_plugin_${malformation})
  list(APPEND wiper_malformed_plugin_definitions
       WIPER_MALFORMED_PLUGIN_${malformation}="$<TARGET_FILE:malformed_plugin_${malformation}>")
endforeach()
add_subdirectory(barrier)
add_subdirectory(python)

wiper_add_test_folder(FOLDER analytic PREFIX analytic LABEL unit LIBS wiper_analytic)
wiper_add_test_folder(FOLDER controllers PREFIX controllers LABEL unit LIBS wiper_controllers
  DEFINITIONS WIPER_EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>"
              WIPER_WRONG_VERSION_PLUGIN="$<TARGET_FILE:wrong_version_plugin>"
              WIPER_NO_ENTRY_PLUGIN="$<TARGET_FILE:no_entry_plugin>"
              WIPER_FAULTY_PLUGIN="$<TARGET_FILE:faulty_plugin>"
              WIPER_ADAPTER_PLUGIN="$<TARGET_FILE:adapter_plugin>"
              WIPER_FAKE_PLUGIN_HOST="$<TARGET_FILE:fake_plugin_host>"
              ${wiper_malformed_plugin_definitions}
  DEPENDS example_plugin wrong_version_plugin no_entry_plugin faulty_plugin adapter_plugin fake_plugin_host
          ${wiper_malformed_plugins})
wiper_add_test_folder(FOLDER sensors PREFIX sensors LABEL unit LIBS wiper_sensors)
# Closed loops: controllers on the analytic plants, through the sensors.
wiper_add_test_folder(FOLDER closed_loop PREFIX closed_loop LABEL unit
  LIBS wiper_closed_loop wiper_analytic wiper_report)

add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(physics)
add_subdirectory(scenario)
add_subdirectory(runner)
add_subdirectory(analysis)
add_subdirectory(render)
add_subdirectory(html_report)
add_subdirectory(faults)
add_subdirectory(cluster)
add_subdirectory(python_module)
add_subdirectory(install)
if(WIPER_FUZZ)
  add_subdirectory(fuzz)
endif()
