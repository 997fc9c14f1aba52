# Per-target settings for the project's own code (never applied to dependencies).
function(wiper_configure_target target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
    # Fused multiply-add changes results between machines and build types;
    # off so that the same input gives the same bytes everywhere.
    -ffp-contract=off)
  if(WIPER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Gives `target` its own include root, build/include/<target>/, holding only
# the headers of the folder that defines it, as <folder>/<name>.h (symbolic
# links to the sources): a library's users reach its headers and those of the
# libraries it links, and nothing else, so a header outside that set is a
# compile error, not a convention (tests/barrier). The folder is the current
# source directory relative to src/ (or to the project root for render/).
# PUBLIC for libraries, PRIVATE for programs. `INTERNAL <subfolder>` stages
# that subfolder's headers (<folder>/<subfolder>/<name>.h) in a second root,
# build/include/<target>-internal/, seen by the target's own sources only: the
# headers that must not leave the library (Bullet types, for instance).
# The target remembers its folder and headers (WIPER_HEADER_FOLDER,
# WIPER_HEADERS) for wiper_install_library.
function(wiper_include_root target scope)
  cmake_parse_arguments(ARG "" "INTERNAL" "" ${ARGN})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  if(folder MATCHES "^\\.\\.")
    file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  # Rebuilt at each configure, so that a removed header does not linger.
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root}/${folder})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  foreach(header ${headers})
    get_filename_component(name ${header} NAME)
    file(CREATE_LINK ${header} ${root}/${folder}/${name} SYMBOLIC)
  endforeach()
  # Installed, a library's headers are include/wiper/<folder>/*.h
  # (cmake/WiperInstall.cmake): one root for the few libraries that install.
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>
                             $<INSTALL_INTERFACE:${WIPER_INSTALL_LIBRARY_INCLUDEDIR}>)
  set_property(TARGET ${target} PROPERTY WIPER_HEADER_FOLDER ${folder})
  set_property(TARGET ${target} PROPERTY WIPER_HEADERS ${headers})
  if(ARG_INTERNAL)
    set(internal_root ${PROJECT_BINARY_DIR}/include/${target}-internal)
    file(REMOVE_RECURSE ${internal_root})
    file(MAKE_DIRECTORY ${internal_root}/${folder}/${ARG_INTERNAL})
    file(GLOB internal_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_INTERNAL}/*.h)
    foreach(header ${internal_headers})
      get_filename_component(name ${header} NAME)
      file(CREATE_LINK ${header} ${internal_root}/${folder}/${ARG_INTERNAL}/${name} SYMBOLIC)
    endforeach()
    target_include_directories(${target} PRIVATE ${internal_root})
  endif()
endfunction()
