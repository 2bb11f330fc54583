# The Cortex-M4F test (issue 8): examples/cortex_m4 built as an outside project against this
# build tree's install (arm-none-eabi-gcc, newlib), run under QEMU (mps2-an386), and compared
# with the same routines on this host in float (bit for bit) and in double (within the float
# error bound). Skipped when the cross toolchain or QEMU is missing (run_cortex_m4.cmake).
set(cortex_m4_dir "${PROJECT_SOURCE_DIR}/examples/cortex_m4")

# The host side: the firmware's impact_cases.hpp in float and double. No contraction into fused
# multiply-adds (as in the firmware), so that float results round as they do on the Cortex-M4F.
add_executable(embedded_compare embedded_compare.cpp)
target_include_directories(embedded_compare PRIVATE "${cortex_m4_dir}" "${CMAKE_CURRENT_SOURCE_DIR}"
                                                    "${PROJECT_SOURCE_DIR}/tests/support")
target_link_libraries(embedded_compare PRIVATE impactgen_example_headers)
target_compile_options(embedded_compare PRIVATE -ffp-contract=off)
set_target_properties(embedded_compare PROPERTIES CXX_STANDARD 17)

# Writes examples/cortex_m4/states.hpp (run by hand when the states should change):
#   build/tests/embedded/embedded_make_states > examples/cortex_m4/states.hpp
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # imported in this directory (runtime/ has its own)
add_executable(embedded_make_states embedded_make_states.cpp)
target_include_directories(embedded_make_states PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                                                        "${PROJECT_SOURCE_DIR}/tests/support")
target_link_libraries(embedded_make_states PRIVATE impactgen_example_headers Eigen3::Eigen)
# GCC 12 flags Eigen's JacobiSVD internals (-Wmaybe-uninitialized, a false positive at -O2)
target_compile_options(embedded_make_states PRIVATE -Wno-maybe-uninitialized)
set_target_properties(embedded_make_states PROPERTIES CXX_STANDARD 17)

find_program(IMPACTGEN_EMBEDDED_CCACHE ccache)
add_test(NAME embedded_cortex_m4
         COMMAND "${CMAKE_COMMAND}"
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cortex_m4
                 -DCOMPARE=$<TARGET_FILE:embedded_compare>
                 -DHOST_HEADERS=${PROJECT_BINARY_DIR}/generated_models
                 -DLAUNCHER=${IMPACTGEN_EMBEDDED_CCACHE}
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/run_cortex_m4.cmake")
# the install reads the whole build tree (as package_find_package does)
set_tests_properties(embedded_cortex_m4 PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: "
                                                   RESOURCE_LOCK impactgen_build_tree TIMEOUT 600)
