# The installed tree, end to end (label e2e): ctest installs the build once per
# run into build/tests/install/prefix (fixture install.into_prefix), builds
# projects that know only that prefix against it (tests/install/consumer and
# examples/), and the tests run the installed program
# from a directory outside the source tree. The Debian package (label long):
# cpack -G DEB once (fixture install.debian_package), then its checks.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(consumer_build ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
set(examples_build ${CMAKE_CURRENT_BINARY_DIR}/examples-build)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/package)

# Where the installed program finds its files (core/installed_files.h).
wiper_add_test(install_installed_files_test LABEL unit SOURCES installed_files_test.cc LIBS wiper_core)

add_test(NAME install.into_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_into_prefix.cmake)
set_tests_properties(install.into_prefix PROPERTIES LABELS e2e FIXTURES_SETUP wiper_installed)

set(against_prefix -DPREFIX=${prefix} -DCOMPILER=${CMAKE_CXX_COMPILER}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
add_test(NAME install.build_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DBINARY=${consumer_build}
                 ${against_prefix} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_against_prefix.cmake)
set_tests_properties(install.build_consumer PROPERTIES LABELS e2e FIXTURES_REQUIRED wiper_installed
                     FIXTURES_SETUP wiper_consumer_built)
# One chain (installed, consumer built, examples built): the tests name only
# its last fixture (gtest_discover_tests takes one value a property), and
# ctest runs the ones it requires before it.
set(examples_source ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME install.build_examples
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${examples_source} -DBINARY=${examples_build}
                 ${against_prefix} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_against_prefix.cmake)
set_tests_properties(install.build_examples PROPERTIES LABELS e2e FIXTURES_REQUIRED wiper_consumer_built
                     FIXTURES_SETUP wiper_examples_built)
set(last_fixture wiper_examples_built)

add_executable(install_installed_tree_test installed_tree_test.cc)
target_link_libraries(install_installed_tree_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
wiper_configure_target(install_installed_tree_test)
target_compile_definitions(install_installed_tree_test PRIVATE
  WIPER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WIPER_EXECUTABLE="${prefix}/bin/wiper"
  WIPER_INSTALL_PREFIX="${prefix}"
  WIPER_CONSUMER_BUILD="${consumer_build}"
  WIPER_EXAMPLES_SOURCE="${examples_source}"
  WIPER_EXAMPLES_BUILD="${examples_build}")
# Everything `cmake --install` copies must be built first.
add_dependencies(install_installed_tree_test installable)
gtest_discover_tests(install_installed_tree_test TEST_PREFIX install.
  PROPERTIES LABELS e2e FIXTURES_REQUIRED ${last_fixture} DISCOVERY_TIMEOUT 60)

# The Debian package (label long: cpack and dpkg-shlibdeps take about 30 s).
add_test(NAME install.debian_package
         COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DOUT=${package_dir}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_debian_package.cmake)
set_tests_properties(install.debian_package PROPERTIES LABELS long FIXTURES_REQUIRED wiper_installed
                     FIXTURES_SETUP wiper_debian_package)
# Debian's interpreter: the fresh system's dpkg status is written by a script.
set(package_python /usr/bin/python3)
if(Python3_EXECUTABLE)
  set(package_python ${Python3_EXECUTABLE})
endif()
add_executable(install_debian_package_test debian_package_test.cc)
target_link_libraries(install_debian_package_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
wiper_configure_target(install_debian_package_test)
target_compile_definitions(install_debian_package_test PRIVATE
  WIPER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WIPER_EXECUTABLE="${prefix}/bin/wiper"
  WIPER_INSTALL_PREFIX="${prefix}"
  WIPER_PACKAGE_DIR="${package_dir}"
  WIPER_VERSION="${PROJECT_VERSION}"
  WIPER_PYTHON="${package_python}"
  WIPER_PACKAGE_CONSUMER_BUILD="${CMAKE_CURRENT_BINARY_DIR}/package-consumer-build"
  WIPER_EXAMPLES_SOURCE="${examples_source}"
  WIPER_PACKAGE_EXAMPLES_BUILD="${CMAKE_CURRENT_BINARY_DIR}/package-examples-build"
  WIPER_CONSUMER_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/consumer"
  WIPER_CONSUMER_COMPILER="${CMAKE_CXX_COMPILER}"
  WIPER_CONSUMER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER}")
add_dependencies(install_debian_package_test installable)
gtest_discover_tests(install_debian_package_test TEST_PREFIX install.
  PROPERTIES LABELS long FIXTURES_REQUIRED wiper_debian_package DISCOVERY_TIMEOUT 60)
