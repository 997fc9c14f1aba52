# ctest fixture (tests/install/CMakeLists.txt): installs the build into a
# fresh prefix, as a user would.
#   cmake -DBUILD_DIR=... -DPREFIX=... -P install_into_prefix.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${status})")
endif()
