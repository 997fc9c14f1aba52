# wiper_physics: the Bullet worlds behind the Plant interface: the Wiper
# machine (hinged arms, a puck), the square wedge with sliding edges (a puck)
# and the ball on a paddle, all one impact-refining world (refining_world.h)
# parameterised by the edges' kinematics and the body. Depends on wiper_core,
# wiper_plant and Bullet (double precision); no bt* type leaves internal/,
# whose headers only this library's sources can include.
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake is broken (relative paths); the .pc files work.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
file(GLOB physics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(wiper_physics ${physics_sources})
target_link_libraries(wiper_physics PUBLIC wiper_core wiper_plant PRIVATE PkgConfig::BULLET)
# Bullet's headers as SYSTEM includes: their warnings are not ours.
target_include_directories(wiper_physics SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
# BT_USE_DOUBLE_PRECISION must match the float64 libraries in every user of Bullet headers.
target_compile_definitions(wiper_physics PRIVATE BT_USE_DOUBLE_PRECISION)
wiper_configure_target(wiper_physics)
wiper_include_root(wiper_physics PUBLIC INTERNAL internal)
