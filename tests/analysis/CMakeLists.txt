# Tests of the analyses: sweep/ and compare/.
add_subdirectory(sweep)
add_subdirectory(compare)
