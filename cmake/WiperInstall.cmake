# What `cmake --install build --prefix P` puts under P (docs/architecture.md,
# "Installed layout"), and the CMake package with which an out-of-tree project
# does `find_package(wiper)`:
#   bin/wiper                   the program
#   share/wiper/models/         the meshes it renders (found relative to bin/)
#   share/wiper/scenarios/      the example scenarios of the README
#   share/doc/wiper/            README.md and docs/ with their pictures
#   include/wiper/<folder>/     the headers of the installed libraries
#   lib/libwiper_*.a            those libraries (static)
#   lib/cmake/wiper/            wiperConfig.cmake, its version file, wiperTargets.cmake
# Included by the top-level CMakeLists after every library is defined.
include(CMakePackageConfigHelpers)

set(WIPER_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/wiper)

# Installs library `target` as wiper::<export_name>: the static library, its
# headers (include/wiper/<folder>/, the folder of its include root, so that
# "analytic/ball_map.h" is found as in the build tree) and the target itself
# in the export set wiperTargets.
function(wiper_install_library target export_name)
  get_target_property(folder ${target} WIPER_HEADER_FOLDER)
  get_target_property(headers ${target} WIPER_HEADERS)
  get_target_property(generated ${target} WIPER_GENERATED_HEADERS)
  if(NOT folder)
    message(FATAL_ERROR "wiper_install_library(${target}): the target has no include root (wiper_include_root)")
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT wiperTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  foreach(list headers generated)
    if(${list})
      install(FILES ${${list}} DESTINATION ${WIPER_INSTALL_LIBRARY_INCLUDEDIR}/${folder})
    endif()
  endforeach()
endfunction()

# The analytic models and what they link (docs/architecture.md): the one
# library of the simulator's own that is useful on its own.
wiper_install_library(wiper_core core)
wiper_install_library(wiper_plant plant)
wiper_install_library(wiper_analytic analytic)
# The controller SDK joins the same export set where it is defined
# (src/controller_sdk); here it only gets its exported name.
if(TARGET wiper_controller_sdk)
  set_target_properties(wiper_controller_sdk PROPERTIES EXPORT_NAME controller_sdk)
endif()

install(TARGETS wiper RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `cmake --build build --target installable`: everything the rules above (and
# those of the subdirectories) copy, and nothing else (no tests, no
# benchmarks); `cmake --install` and cpack build nothing themselves
# (cmake/WiperPackage.cmake).
add_custom_target(installable)
add_dependencies(installable wiper wiper_core wiper_analytic)
foreach(optional wiper-plugin-host wiper_python_module)
  if(TARGET ${optional})
    add_dependencies(installable ${optional})
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${WIPER_INSTALL_MODELSDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wiper/scenarios)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# docs/ as a folder, so that the README's links (docs/x.md) and the pictures
# the pages show (x.png, reproductions/x.png) still resolve.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg")

install(EXPORT wiperTargets NAMESPACE wiper:: FILE wiperTargets.cmake DESTINATION ${WIPER_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wiperConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/package/wiperConfig.cmake
                              INSTALL_DESTINATION ${WIPER_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/wiperConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/wiperConfig.cmake ${PROJECT_BINARY_DIR}/package/wiperConfigVersion.cmake
        DESTINATION ${WIPER_INSTALL_CMAKEDIR})
