# The physics world and plant against closed forms and the exact planar model.
file(GLOB physics_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${physics_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(physics_${stem} LABEL unit SOURCES ${source}
                 LIBS wiper_physics wiper_analytic wiper_closed_loop wiper_controllers wiper_sensors)
endforeach()
