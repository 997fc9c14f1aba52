# The scenario loader: valid files, include and --set semantics, round trips,
# the corpus of malformed files (malformed/NAME.yaml, each with the exact
# message it must get in NAME.expected), and `wiper validate`.
wiper_add_test_folder(PREFIX scenario LABEL unit LIBS wiper_scenario EXCLUDE validate_command_test
  DEFINITIONS WIPER_SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The validate subcommand, on a CLI11 app of its own (main.cc need not know it).
wiper_add_test(scenario_validate_command_test LABEL unit
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/validate_command_test.cc
          ${PROJECT_SOURCE_DIR}/src/cli/validate_command.cc
  LIBS wiper_scenario CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_validate_command_test PRIVATE
  WIPER_SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The program's own headers (its include root is private to it).
target_include_directories(scenario_validate_command_test PRIVATE $<TARGET_PROPERTY:wiper,INCLUDE_DIRECTORIES>)
