# The renderer: recordings read strictly, frames that show the truth, valid videos.
file(GLOB render_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${render_tests})
  get_filename_component(stem ${source} NAME_WE)
  if(stem STREQUAL "cli_test")
    # The wiper program end to end.
    wiper_add_test(render_${stem} LABEL e2e SOURCES ${source} LIBS wiper_render)
    target_compile_definitions(render_${stem} PRIVATE WIPER_EXECUTABLE="$<TARGET_FILE:wiper>")
    add_dependencies(render_${stem} wiper)
  else()
    wiper_add_test(render_${stem} LABEL unit SOURCES ${source} LIBS wiper_render)
  endif()
endforeach()
