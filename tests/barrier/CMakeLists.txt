# The information barrier, proved by the compiler: a source compiled with the
# controllers library's own include directories (what any file of
# src/controllers/ sees) cannot include the plant's truth, a physics or
# analytic model, a sensor or a scenario. Each forbidden header gets a target,
# outside `all`, that includes it; its test builds that target and passes only
# when the compiler reports exactly that header as not found. A control target,
# the same source with only the controller interface, must build, so that a
# broken setup cannot pass for a barrier.
set(forbidden_headers
  plant/plant.h
  plant/impact_record.h
  physics/physics_plant.h
  analytic/wedge_map.h
  sensors/impact_sensor.h
  scenario/scenario.h)

function(barrier_target name header)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cc)
  file(WRITE ${source} "#include \"controllers/controller.h\"\n#include \"${header}\"\nint main() { return 0; }\n")
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  # What a controller's own source sees (the library's private and public
  # include directories) and what a user of the library sees (its usage
  # requirements, transitively).
  target_include_directories(${name} PRIVATE $<TARGET_PROPERTY:wiper_controllers,INCLUDE_DIRECTORIES>)
  target_link_libraries(${name} PRIVATE wiper_controllers)
endfunction()

barrier_target(barrier_control controllers/registry.h)
add_test(NAME barrier.controller_interface_compiles
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target barrier_control)
set_tests_properties(barrier.controller_interface_compiles PROPERTIES LABELS unit RESOURCE_LOCK barrier_build)

foreach(header ${forbidden_headers})
  string(MAKE_C_IDENTIFIER ${header} id)
  barrier_target(barrier_${id} ${header})
  add_test(NAME barrier.controllers_cannot_include_${id}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target barrier_${id})
  string(REPLACE "." "\\." pattern ${header})
  set_tests_properties(barrier.controllers_cannot_include_${id} PROPERTIES
    LABELS unit RESOURCE_LOCK barrier_build
    PASS_REGULAR_EXPRESSION "${pattern}: No such file or directory")
endforeach()
