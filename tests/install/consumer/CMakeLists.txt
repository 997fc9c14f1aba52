# A project outside wiper's tree that uses the installed package and nothing
# else: find_package(wiper) (CMAKE_PREFIX_PATH or wiper_DIR) and wiper::analytic.
# Built by tests/install against a fresh prefix.
cmake_minimum_required(VERSION 3.25)
project(wiper_package_consumer LANGUAGES CXX)

find_package(wiper 0.1 REQUIRED)

add_executable(analytic_probe analytic_probe.cc)
target_link_libraries(analytic_probe PRIVATE wiper::analytic)
target_compile_features(analytic_probe PRIVATE cxx_std_20)
