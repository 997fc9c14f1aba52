# wiper_control (python/wiper_control/) in its own interpreter, driven over a
# socketpair by a harness that speaks the wire protocol itself
# (test_host.py). Debian's python3 only.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the tests and the tools")
add_test(NAME python_wiper_control_host
         COMMAND ${Python3_EXECUTABLE} -B -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -p "test_*.py")
set_tests_properties(python_wiper_control_host PROPERTIES LABELS unit
                     ENVIRONMENT "WIPER_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python")
