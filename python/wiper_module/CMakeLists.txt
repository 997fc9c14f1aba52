# The Python module `wiper` (docs/python.md): the analytic models of
# src/analytic from Python, through pybind11. Built only when Debian's
# pybind11-dev (and python3-dev) are installed; the program does not need it.
option(WIPER_BUILD_PYTHON_MODULE "Build the Python module wiper when pybind11 is found" ON)
# The tests' setup (scripts/setup.sh tests) installs pybind11 and asks for the
# module, so that its tests cannot silently drop out of the suite.
option(WIPER_REQUIRE_PYTHON_MODULE "Fail the configuration when the Python module cannot be built" OFF)
if(NOT WIPER_BUILD_PYTHON_MODULE)
  return()
endif()
# A sanitized extension cannot load into Debian's uninstrumented interpreter
# (the sanitizer's runtime must come first), so the sanitized build
# (scripts/sanitize.sh) leaves the module out; the library it calls is
# sanitized through its own tests.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "wiper: the Python module is not built with sanitizers")
  return()
endif()
# Debian's interpreter, never one found first on PATH (a pyenv shim, say).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(WIPER_REQUIRE_PYTHON_MODULE)
    message(FATAL_ERROR "wiper: the Python module cannot be built: install python3-dev and pybind11-dev (scripts/setup.sh tests)")
  endif()
  message(STATUS "wiper: the Python module is not built (needs python3-dev and pybind11-dev)")
  return()
endif()
message(STATUS "wiper: the Python module is built for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# NO_EXTRAS: no link-time optimisation (the numbers come from the library, and
# LTO would cost more build time than the module's whole compile).
pybind11_add_module(wiper_python_module MODULE NO_EXTRAS ${module_sources})
target_link_libraries(wiper_python_module PRIVATE wiper_analytic)
target_include_directories(wiper_python_module PRIVATE ${PROJECT_SOURCE_DIR}/python)
wiper_configure_target(wiper_python_module)
# -O2 for the bindings, whatever the build type's flags: their speed is the
# library's, their compile time is not.
target_compile_options(wiper_python_module PRIVATE -O2)
# build/python/wiper.cpython-*.so: PYTHONPATH=build/python imports it.
set_target_properties(wiper_python_module PROPERTIES
  OUTPUT_NAME wiper
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# A shared object links the static libraries it uses: they must be
# position-independent (no change to their numbers).
set_property(TARGET wiper_analytic wiper_core PROPERTY POSITION_INDEPENDENT_CODE ON)

install(TARGETS wiper_python_module LIBRARY DESTINATION ${WIPER_INSTALL_PYTHONDIR})
