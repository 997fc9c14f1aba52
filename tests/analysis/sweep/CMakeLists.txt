# The sweep library (unit), the wiper sweep command and its GNU parallel
# recipe and a small period-two map (e2e), and the bundled sweeps of Figs. 6.5,
# 6.6 and 6.8 against their analytic regions (long).
set(sweep_e2e_tests sweep_cli_test gnu_parallel_test period_two_sweep_test refined_sweep_cli_test exact_scoring_cli_test)
set(sweep_long_tests fig_6_5_physics_test fig_6_6_6_8_sweeps_test refined_fig_6_5_map_test exact_loop_sweeps_test)
foreach(stem ${sweep_e2e_tests})
  wiper_add_program_test(sweep_${stem} LABEL e2e SOURCES ${stem}.cc LIBS nlohmann_json::nlohmann_json)
endforeach()
foreach(stem ${sweep_long_tests})
  wiper_add_program_test(sweep_${stem} LABEL long SOURCES ${stem}.cc LIBS nlohmann_json::nlohmann_json)
endforeach()
wiper_add_test_folder(PREFIX sweep LABEL unit LIBS wiper_sweep EXCLUDE ${sweep_e2e_tests} ${sweep_long_tests})
