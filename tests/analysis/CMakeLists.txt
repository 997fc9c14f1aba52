# Tests of the analyses: sweep/ and compare/.
foreach(part sweep compare)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
