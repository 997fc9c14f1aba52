# The renderer: recordings read strictly, frames that show the truth, valid videos.
wiper_add_test_folder(PREFIX render LABEL unit LIBS wiper_render EXCLUDE cli_test)
# The wiper program end to end.
wiper_add_test(render_cli_test LABEL e2e SOURCES cli_test.cc LIBS wiper_render)
target_compile_definitions(render_cli_test PRIVATE WIPER_EXECUTABLE="$<TARGET_FILE:wiper>")
add_dependencies(render_cli_test wiper)
