# One scenario run end to end and its run directory.
# The bundled scenarios, for the tests that run them.
wiper_add_test_folder(PREFIX runner LABEL unit LIBS wiper_runner
  DEFINITIONS WIPER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
