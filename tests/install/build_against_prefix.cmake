# ctest fixture (tests/install/CMakeLists.txt): configures and builds a
# project outside wiper's build against the installed prefix only
# (CMAKE_PREFIX_PATH), in a fresh build directory.
#   cmake -DSOURCE=... -DBINARY=... -DPREFIX=... [-DCOMPILER=... -DLAUNCHER=...
#         -DCXX_FLAGS=... -DLINKER_FLAGS=...] -P build_against_prefix.cmake
# The compiler and its flags are the installed libraries' own (a sanitizer
# build installs sanitized static libraries, which need the same flags).
file(REMOVE_RECURSE ${BINARY})
set(configure ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(COMPILER)
  list(APPEND configure -DCMAKE_CXX_COMPILER=${COMPILER})
endif()
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(CXX_FLAGS)
  list(APPEND configure "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
if(LINKER_FLAGS)
  list(APPEND configure "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}" "-DCMAKE_SHARED_LINKER_FLAGS=${LINKER_FLAGS}"
       "-DCMAKE_MODULE_LINKER_FLAGS=${LINKER_FLAGS}")
endif()
foreach(step configure build)
  if(step STREQUAL build)
    set(command ${CMAKE_COMMAND} --build ${BINARY} -j 2)
  else()
    set(command ${configure})
  endif()
  execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${step} of ${SOURCE} against ${PREFIX} failed (${status}):\n${out}")
  endif()
endforeach()
