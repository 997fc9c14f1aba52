# Controller plugins built as shared libraries, loaded by the tests (and by
# bench/controller_bench.cc): one that works, one for another ABI version, one
# without the entry point, and one that throws, returns NaN, fails, blocks or
# crashes on demand (tests/faults/, tests/cli/run_plugin_test.cc).
foreach(plugin example_plugin wrong_version_plugin no_entry_plugin faulty_plugin)
  add_library(${plugin} MODULE ${plugin}.cc)
  target_link_libraries(${plugin} PRIVATE wiper_controller_sdk)
  wiper_configure_target(${plugin})
endforeach()
