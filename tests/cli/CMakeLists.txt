# End-to-end checks of the wiper program: exit codes, messages, files written.
wiper_add_test_folder(PREFIX cli LABEL e2e PROGRAM LIBS nlohmann_json::nlohmann_json
  DEFINITIONS WIPER_EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>" WIPER_FAULTY_PLUGIN="$<TARGET_FILE:faulty_plugin>"
              WIPER_ADAPTER_PLUGIN="$<TARGET_FILE:adapter_plugin>"
              WIPER_BARRIER_PROBE_PLUGIN="$<TARGET_FILE:barrier_probe_plugin>"
              WIPER_MALFORMED_PLUGIN_3="$<TARGET_FILE:malformed_plugin_3>"
              WIPER_EXAMPLES_DIR="$<TARGET_FILE_DIR:phase_locked_sinusoid>"
  DEPENDS example_plugin faulty_plugin adapter_plugin barrier_probe_plugin malformed_plugin_3
          phase_locked_sinusoid blind_mirror)
