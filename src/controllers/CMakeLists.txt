# wiper_controllers: the controller interface, the registry of built-ins and the
# loader of external plugins. It links ONLY wiper_core, the vocabulary types: a
# controller cannot include a plant, a model or a sensor, so it cannot see the
# puck. (The build enforces it: no other include directory or library is given.)
file(GLOB controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_controllers ${controller_sources})
target_link_libraries(wiper_controllers PUBLIC wiper_core PRIVATE ${CMAKE_DL_LIBS})
wiper_configure_target(wiper_controllers)
