# The comparison of the physics plant with the analytic maps (src/analysis/compare).
wiper_add_test_folder(PREFIX compare LABEL unit LIBS wiper_compare)
# The bundled scenarios, for the tests that load them.
target_compile_definitions(compare_compare_setup_test PRIVATE WIPER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
