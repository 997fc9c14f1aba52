# Controller plugins built as shared libraries, loaded by the tests (and by
# bench/controller_bench.cc). ABI 1: one that works, one for another ABI
# version, one without the entry point, and one that throws, returns NaN,
# fails, blocks or crashes on demand (tests/faults/, tests/cli/run_plugin_test.cc).
# ABI 2: one written with the C++ adapter (wiper/controller.hpp), one that
# searches its own process for the scenario's secrets (the sealed barrier),
# and malformed tables, one library per malformation.
foreach(plugin example_plugin wrong_version_plugin no_entry_plugin faulty_plugin adapter_plugin barrier_probe_plugin)
  add_library(${plugin} MODULE ${plugin}.cc)
  target_link_libraries(${plugin} PRIVATE wiper_controller_sdk)
  wiper_configure_target(${plugin})
endforeach()
foreach(malformation RANGE 1 8)
  add_library(malformed_plugin_${malformation} MODULE malformed_plugin.cc)
  target_link_libraries(malformed_plugin_${malformation} PRIVATE wiper_controller_sdk)
  target_compile_definitions(malformed_plugin_${malformation} PRIVATE WIPER_MALFORMATION=${malformation})
  wiper_configure_target(malformed_plugin_${malformation})
endforeach()
# The examples/ plugins, built against the SDK target of this build as a user
# builds them against the installed one (tests/cli/examples_test.cc runs them).
add_subdirectory(${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/examples)
# A plugin host that breaks the protocol on demand (tests/controllers/plugin_host_test.cc).
add_executable(fake_plugin_host fake_plugin_host.cc)
target_link_libraries(fake_plugin_host PRIVATE wiper_controllers)
wiper_configure_target(fake_plugin_host)
