# End-to-end checks of the wiper program: exit codes, messages, files written.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${cli_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(cli_${stem} LABEL e2e SOURCES ${source} LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_${stem} PRIVATE
    WIPER_EXECUTABLE="$<TARGET_FILE:wiper>"
    WIPER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WIPER_EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>"
    WIPER_FAULTY_PLUGIN="$<TARGET_FILE:faulty_plugin>")
  add_dependencies(cli_${stem} wiper example_plugin faulty_plugin)
endforeach()
