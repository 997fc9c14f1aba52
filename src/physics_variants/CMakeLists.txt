# wiper_physics_variants: the Bullet worlds of the square wedge with sliding
# edges and of the 1D ball on a paddle, behind the Plant interface. Reuses the
# physics library's public specs (physics_model.h); no bt* type leaves this
# folder's internal headers (plate_bullet_world.h, plate_world_impl.h).
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake is broken (relative paths); the .pc files work.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
file(GLOB physics_variants_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_physics_variants ${physics_variants_sources})
target_link_libraries(wiper_physics_variants PUBLIC wiper_core wiper_physics PRIVATE PkgConfig::BULLET)
# Bullet's headers as SYSTEM includes: their warnings are not ours.
target_include_directories(wiper_physics_variants SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
# BT_USE_DOUBLE_PRECISION must match the float64 libraries in every user of Bullet headers.
target_compile_definitions(wiper_physics_variants PRIVATE BT_USE_DOUBLE_PRECISION)
wiper_configure_target(wiper_physics_variants)
wiper_include_root(wiper_physics_variants PUBLIC)
