# Faults (docs/reliability.md): sensors that miss, invent and delay impacts,
# plugins that throw, return NaN, fail, block or crash (in process and in the
# plugin host), motors that saturate, a puck that escapes. Each run must end
# with a clear status; nothing may crash or hang the test program.
wiper_add_test_folder(PREFIX faults LABEL unit LIBS wiper_runner
  DEFINITIONS WIPER_FAULTY_PLUGIN="$<TARGET_FILE:faulty_plugin>"
              WIPER_EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>"
              WIPER_WRONG_VERSION_PLUGIN="$<TARGET_FILE:wrong_version_plugin>"
  DEPENDS faulty_plugin example_plugin wrong_version_plugin)

# Not a test: the survival measurement behind scripts/survival.sh.
add_executable(faults_survival survival.cc)
target_link_libraries(faults_survival PRIVATE wiper_runner)
wiper_configure_target(faults_survival)
