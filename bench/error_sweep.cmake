# impactgen_error_sweep: the error sweep over the hard-case families (error_sweep.cpp), included
# by bench/CMakeLists.txt. Run it as `impactgen_error_sweep --out FILE.csv`. The families and
# the evaluation live in the library impactgen_hard_cases (tests/support/hard_cases.cmake),
# shared with the accuracy tests.
include("${impactgen_SOURCE_DIR}/tests/support/hard_cases.cmake")

add_executable(impactgen_error_sweep "${CMAKE_CURRENT_LIST_DIR}/error_sweep.cpp")
target_link_libraries(impactgen_error_sweep PRIVATE impactgen_hard_cases)
