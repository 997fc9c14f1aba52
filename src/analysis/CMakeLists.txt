# The analyses built on scenario runs: sweep/ (parameter grids into stability
# maps, wiper_sweep) and compare/ (physics against the analytic maps,
# wiper_compare).
foreach(part sweep compare)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
