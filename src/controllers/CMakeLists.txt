# wiper_controllers: the controller interface, the registry of built-ins and the
# loader of external plugins. It links ONLY wiper_core, the vocabulary types: a
# controller cannot include a plant, a model or a sensor, so it cannot see the
# puck. The build enforces it: each library's include root holds only its own
# headers (cmake/WiperTarget.cmake), and tests/barrier proves that a source
# compiled as a controller cannot include the plant's truth.
file(GLOB controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_controllers ${controller_sources})
target_link_libraries(wiper_controllers PUBLIC wiper_core wiper_controller_sdk PRIVATE ${CMAKE_DL_LIBS})
wiper_configure_target(wiper_controllers)
wiper_include_root(wiper_controllers PUBLIC)

target_compile_definitions(wiper_controllers PRIVATE
  WIPER_INSTALL_PYTHONDIR="${WIPER_INSTALL_PYTHONDIR}"
  WIPER_SOURCE_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/wiper_control DESTINATION ${WIPER_INSTALL_PYTHONDIR}
        PATTERN __pycache__ EXCLUDE)
