# Installs the build into PREFIX and imports the installed module with
# Debian's python3 from PREFIX/PYTHONDIR alone (not from the build tree).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${status}")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${PYTHONDIR}
          /usr/bin/python3 -B -c
          "import wiper, os; assert os.path.realpath(wiper.__file__).startswith(os.path.realpath('${PREFIX}')), wiper.__file__; r = wiper.fixed_point('rotational', amplitude_deg=10); assert r['verdict'] == 'stable', r['verdict']; print(wiper.__file__)"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "import wiper from ${PREFIX}/${PYTHONDIR} failed:\n${out}${err}")
endif()
message(STATUS "imported ${out}")
