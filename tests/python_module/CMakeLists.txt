# The Python module `wiper` (python/wiper_module/) against the program: the
# same numbers as `wiper analytic ... --json`, to the last bit, the program's
# error messages, the docstrings, and an import from an installed prefix.
# Debian's interpreter, the module from the build tree.
if(NOT TARGET wiper_python_module)
  return()
endif()
foreach(suite parity errors maps docs)
  add_test(NAME python_module.${suite}
           COMMAND /usr/bin/python3 -B -m unittest -v test_${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_module.${suite} PROPERTIES LABELS e2e ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:wiper_python_module>;WIPER_EXECUTABLE=$<TARGET_FILE:wiper>")
endforeach()
# cmake --install into a temporary prefix, then import from P/${WIPER_INSTALL_PYTHONDIR}.
add_test(NAME python_module.installed_import
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/installed
                 -DPYTHONDIR=${WIPER_INSTALL_PYTHONDIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_import.cmake)
set_tests_properties(python_module.installed_import PROPERTIES LABELS e2e)
