# The physics variants (square wedge with sliding edges, ball on a paddle)
# against closed forms and the analytic plants.
file(GLOB physics_variants_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${physics_variants_tests})
  get_filename_component(stem ${source} NAME_WE)
  wiper_add_test(physics_variants_${stem} LABEL unit SOURCES ${source}
                 LIBS wiper_physics_variants wiper_analytic)
endforeach()
