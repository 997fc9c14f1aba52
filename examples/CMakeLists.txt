# Controllers written as a user of wiper writes them: against the installed
# SDK only (find_package(wiper) and wiper::controller_sdk), nothing from the
# source tree. Configure with the prefix wiper was installed to:
#
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>   (or -Dwiper_DIR=<prefix>/lib/cmake/wiper)
#   cmake --build build-examples
#   wiper run examples/phase_locked_sinusoid/phase_locked_sinusoid.yaml   (with WIPER_PLUGIN_PATH=build-examples)
cmake_minimum_required(VERSION 3.25)
project(wiper_examples LANGUAGES CXX)

# Inside wiper's own build (tests/plugins), the SDK target already exists.
if(NOT TARGET wiper::controller_sdk)
  find_package(wiper REQUIRED)
endif()

# Each example is a plugin named after its folder: lib<name>.so, found by
# `controller: {plugin: <name>}` through WIPER_PLUGIN_PATH.
foreach(example phase_locked_sinusoid blind_mirror)
  add_library(${example} MODULE ${example}/${example}.cc)
  target_link_libraries(${example} PRIVATE wiper::controller_sdk)
  target_compile_features(${example} PRIVATE cxx_std_17)
  set_target_properties(${example} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
