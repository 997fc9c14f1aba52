# End-to-end checks of the wiper program: exit codes, messages, files written.
wiper_add_test_folder(PREFIX cli LABEL e2e PROGRAM LIBS nlohmann_json::nlohmann_json
  DEFINITIONS WIPER_EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>" WIPER_FAULTY_PLUGIN="$<TARGET_FILE:faulty_plugin>"
  DEPENDS example_plugin faulty_plugin)
