# The analyses built on scenario runs and closed loops: sweep/ (parameter grids
# into stability maps, wiper_sweep), compare/ (physics against the analytic
# maps, wiper_compare) and figures/ (the closed-loop figures 4.5 and 7.1,
# wiper_figures).
add_subdirectory(sweep)
add_subdirectory(compare)
add_subdirectory(figures)
