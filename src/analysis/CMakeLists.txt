# The analyses built on scenario runs: sweep/ (parameter grids into stability
# maps, wiper_sweep) and compare/ (physics against the analytic maps,
# wiper_compare).
add_subdirectory(sweep)
add_subdirectory(compare)
