# wiper_render: draws run recordings (docs/recording.md) offscreen and encodes
# them to video. It reads recordings and never steps a plant.
find_package(PkgConfig REQUIRED)
# Only libOSMesa: linking libGL/libOpenGL (glvnd, as OpenGL::GL does) would send
# every GL call to a context-less dispatch where nothing renders and nothing
# fails. libOSMesa exports the whole GL API itself.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_package(assimp REQUIRED)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_render ${render_sources})
wiper_include_root(wiper_render PUBLIC)
target_link_libraries(wiper_render
  PUBLIC wiper_core wiper_report
  PRIVATE PkgConfig::OSMESA PkgConfig::PNG assimp::assimp nlohmann_json::nlohmann_json)
# The meshes the scene loads when no other models directory is given: the
# installed ones, found from the program's own directory (bin/), else (in the
# build tree) the source tree's.
file(RELATIVE_PATH installed_models ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${WIPER_INSTALL_MODELSDIR})
target_compile_definitions(wiper_render PRIVATE WIPER_INSTALLED_MODELS_DIR="${installed_models}"
                                                WIPER_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
wiper_configure_target(wiper_render)
