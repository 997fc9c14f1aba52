# wiper_core: the vocabulary shared by every library (units, errors, version,
# where the installed program finds its files).
# Depends on nothing of ours.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)
add_library(wiper_core
  control_types.cc
  file_error.cc
  installed_files.cc
  parameter_error.cc
  units.cc
)
target_include_directories(wiper_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
# Installed beside core's own headers (cmake/WiperInstall.cmake).
set_property(TARGET wiper_core PROPERTY WIPER_GENERATED_HEADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h)
wiper_include_root(wiper_core PUBLIC)
target_link_libraries(wiper_core PUBLIC Eigen3::Eigen)
wiper_configure_target(wiper_core)
