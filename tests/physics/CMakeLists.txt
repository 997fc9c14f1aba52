# The physics world and plant against closed forms and the exact planar model.
wiper_add_test_folder(PREFIX physics LABEL unit
  LIBS wiper_physics wiper_analytic wiper_closed_loop wiper_controllers wiper_sensors)

# The physics library's internal headers (Bullet types) are private to it: a
# user of wiper_physics that includes one fails to compile. The target is
# outside `all`; its test builds it and passes only when the compiler reports
# exactly that header as not found.
set(physics_internal_source ${CMAKE_CURRENT_BINARY_DIR}/physics_internal_user.cc)
file(WRITE ${physics_internal_source}
     "#include \"physics/refining_world.h\"\n#include \"physics/internal/bullet_world.h\"\nint main() { return 0; }\n")
add_library(physics_internal_user OBJECT EXCLUDE_FROM_ALL ${physics_internal_source})
target_link_libraries(physics_internal_user PRIVATE wiper_physics)
add_test(NAME physics.internal_headers_are_private
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target physics_internal_user)
set_tests_properties(physics.internal_headers_are_private PROPERTIES
  LABELS unit RESOURCE_LOCK barrier_build
  PASS_REGULAR_EXPRESSION "physics/internal/bullet_world\\.h: No such file or directory")
