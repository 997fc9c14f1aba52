cmake_minimum_required(VERSION 3.25)
project(wiper VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Simulator of the Wiper impact-juggling robot and its analytic models")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WIPER_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(WIPER_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(WIPER_WERROR "Treat warnings in the project's code as errors" OFF)

# The installed layout (cmake/WiperInstall.cmake), known before the libraries
# are defined: their include roots and the program's search for its meshes use it.
include(GNUInstallDirs)
set(WIPER_INSTALL_LIBRARY_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/wiper)
set(WIPER_INSTALL_MODELSDIR ${CMAKE_INSTALL_DATADIR}/wiper/models)
# Python modules (the analytic module `wiper`, the controller SDK
# `wiper_control`): Debian's directory for its own python3.
set(WIPER_INSTALL_PYTHONDIR lib/python3/dist-packages CACHE STRING
    "Where the Python modules install, relative to the prefix")
include(cmake/WiperTarget.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/plant)
add_subdirectory(src/analytic)
add_subdirectory(src/report)
add_subdirectory(src/sensors)
add_subdirectory(src/physics)
add_subdirectory(src/controller_sdk)
add_subdirectory(src/controllers)
add_subdirectory(src/plugin_host)
add_subdirectory(src/closed_loop)
add_subdirectory(src/scenario)
add_subdirectory(src/runner)
add_subdirectory(src/analysis)
add_subdirectory(src/html_report)
add_subdirectory(render)
add_subdirectory(src/cli)
# The Python module `wiper` (docs/python.md), when pybind11 is installed.
add_subdirectory(python/wiper_module)

include(cmake/WiperInstall.cmake)
include(cmake/WiperPackage.cmake)

if(WIPER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(WIPER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
