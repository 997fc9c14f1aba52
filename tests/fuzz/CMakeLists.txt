# libFuzzer targets for the three readers of untrusted files: scenarios, sweep
# files and run recordings (docs/reliability.md). Built only with
# -DWIPER_FUZZ=ON and clang; scripts/fuzz.sh configures such a build (with
# -fsanitize=fuzzer-no-link,address,undefined on the whole project, so that the
# readers' own code is instrumented; yaml-cpp and the other Debian libraries
# are not, and are fuzzed only as far as their results reach our code).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "WIPER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "WIPER_FUZZ without -fsanitize=fuzzer-no-link in CMAKE_CXX_FLAGS: the libraries "
                  "are not instrumented and the fuzzers run nearly blind (use scripts/fuzz.sh)")
endif()

# One fuzz target: FILE.cc linked with -fsanitize=fuzzer (libFuzzer's main).
function(wiper_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  wiper_configure_target(${name})
endfunction()

wiper_add_fuzzer(fuzz_scenario SOURCES scenario_fuzzer.cc LIBS wiper_scenario)

# The sweep and recording readers live in libraries that also run plants and
# draw frames (Bullet, OSMesa); their reading code depends on nothing of that,
# so the fuzzers compile just the readers' files.
set(sweep_dir ${PROJECT_SOURCE_DIR}/src/analysis/sweep)
if(EXISTS ${sweep_dir}/sweep_spec.cc)
  wiper_add_fuzzer(fuzz_sweep SOURCES sweep_fuzzer.cc ${sweep_dir}/sweep_spec.cc LIBS wiper_scenario)
endif()

set(render_dir ${PROJECT_SOURCE_DIR}/render)
if(EXISTS ${render_dir}/read_recording.cc)
  wiper_add_fuzzer(fuzz_recording
    SOURCES recording_fuzzer.cc ${render_dir}/read_recording.cc ${render_dir}/read_recording_json.cc
            ${render_dir}/csv_reader.cc
    LIBS wiper_core nlohmann_json::nlohmann_json)
  target_include_directories(fuzz_recording PRIVATE ${PROJECT_SOURCE_DIR})
endif()
