# Faults (docs/reliability.md): sensors that miss, invent and delay impacts,
# plugins that throw, return NaN, fail, block or crash (in process and in the
# plugin host), motors that saturate, a puck that escapes. Each run must end
# with a clear status; nothing may crash or hang the test program.
file(GLOB fault_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${fault_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(faults_${stem} LABEL unit SOURCES ${source} LIBS wiper_runner)
  target_compile_definitions(faults_${stem} PRIVATE
    WIPER_FAULTY_PLUGIN="$<TARGET_FILE:faulty_plugin>"
    WIPER_EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>"
    WIPER_WRONG_VERSION_PLUGIN="$<TARGET_FILE:wrong_version_plugin>")
  add_dependencies(faults_${stem} faulty_plugin example_plugin wrong_version_plugin)
endforeach()

# Not a test: the survival measurement behind scripts/survival.sh.
add_executable(faults_survival survival.cc)
target_link_libraries(faults_survival PRIVATE wiper_runner)
wiper_configure_target(faults_survival)
