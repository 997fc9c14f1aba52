# `wiper report` (src/html_report): the library's pieces (unit), the command's
# refusals and bounds (e2e), and the pages in headless Chromium (e2e).
wiper_add_test(html_report_pieces_test LABEL unit SOURCES pieces_test.cc LIBS wiper_html_report)

wiper_add_program_test(html_report_command_test LABEL e2e SOURCES report_command_test.cc LIBS nlohmann_json::nlohmann_json)

# The browser test is one ctest test, not one per case: its cases share the
# three directories it makes and one browser. Reported as skipped (with the
# reason in its output) when chromium is not installed; scripts/setup.sh
# installs it for the tests.
add_executable(html_report_browser_test report_browser_test.cc devtools_pipe.cc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(REPORT_TEST_PNG REQUIRED IMPORTED_TARGET libpng)
target_link_libraries(html_report_browser_test PRIVATE nlohmann_json::nlohmann_json PkgConfig::REPORT_TEST_PNG
                      GTest::gtest_main)
wiper_configure_target(html_report_browser_test)
add_test(NAME html_report_browser_test COMMAND html_report_browser_test)
set_tests_properties(html_report_browser_test PROPERTIES LABELS e2e TIMEOUT 300
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

wiper_use_program(html_report_browser_test)
