# ctest fixture (tests/install/CMakeLists.txt): `cpack -G DEB` of the build
# into a fresh directory, as docs/architecture.md's "Installed layout" says.
#   cmake -DCPACK=cpack -DBUILD_DIR=... -DOUT=... -P make_debian_package.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CPACK} --config ${BUILD_DIR}/CPackConfig.cmake -G DEB -B ${OUT}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cpack -G DEB failed (${status}):\n${out}")
endif()
