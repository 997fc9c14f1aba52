# wiper-plugin-host: the C plugin host (controllers/plugin_host.h), a separate
# executable that the wiper program starts by exec to run a controller
# plugin, so that the plugin's process holds only what the protocol sends it.
# Built next to the wiper program, where the program looks for it first;
# installed to libexec/wiper.
add_executable(wiper-plugin-host main.cc serve.cc)
target_link_libraries(wiper-plugin-host PRIVATE wiper_controllers)
wiper_configure_target(wiper-plugin-host)
wiper_include_root(wiper-plugin-host PRIVATE)
set_target_properties(wiper-plugin-host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
include(GNUInstallDirs)
install(TARGETS wiper-plugin-host RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/wiper)
