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

include(cmake/WiperTarget.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/analytic)
add_subdirectory(src/report)
add_subdirectory(src/sensors)
add_subdirectory(src/controllers)
add_subdirectory(src/run)
add_subdirectory(src/cli)

if(WIPER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(WIPER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
