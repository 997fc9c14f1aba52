# Tests of the analyses: sweep/, compare/ and figures/
add_subdirectory(sweep)
add_subdirectory(compare)

# The closed-loop figures 4.5 and 7.1.
wiper_add_test_folder(FOLDER figures PREFIX figures LABEL unit LIBS wiper_figures wiper_report)
