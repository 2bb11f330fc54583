# The hard-case families (hard_cases.hpp) as the static library impactgen_hard_cases, shared by
# the accuracy tests (tests/CMakeLists.txt) and the error sweep (bench/error_sweep.cmake);
# whichever includes this file first defines it. It generates, in the build tree only
# (models/hard/*.toml stay out of the checked-in generated/ set):
#   generated_hard/<stem>.hpp           auto strategy, models/hard/*.toml (models/*.toml: the
#                                       example headers)
#   generated_hard/<stem>_cofactor.hpp  --strategy cofactor, every model of the families
#   generated_hard/<stem>_qr.hpp        --strategy qr, every model of the families
#   generated_hard/<stem>_householder.hpp  --strategy householder, every model of the families
if(TARGET impactgen_hard_cases)
  return()
endif()

set(hard_case_dir "${impactgen_BINARY_DIR}/generated_hard")
file(GLOB hard_case_models CONFIGURE_DEPENDS "${impactgen_SOURCE_DIR}/models/hard/*.toml")
set(hard_case_all_models ${hard_case_models})
foreach(stem IN ITEMS double_pendulum_wall triple_pendulum_wall pendulum_slanted_wall
                      sphere_point_plane double_pendulum_angles)
  list(APPEND hard_case_all_models "${impactgen_SOURCE_DIR}/models/${stem}.toml")
endforeach()

impactgen_generate(impactgen_hard_headers_auto MODELS ${hard_case_models}
                   OUTPUT_DIR "${hard_case_dir}")
impactgen_generate(impactgen_hard_headers_cofactor MODELS ${hard_case_all_models}
                   OUTPUT_DIR "${hard_case_dir}" STRATEGY cofactor SUFFIX _cofactor)
impactgen_generate(impactgen_hard_headers_qr MODELS ${hard_case_all_models}
                   OUTPUT_DIR "${hard_case_dir}" STRATEGY qr SUFFIX _qr)
impactgen_generate(impactgen_hard_headers_householder MODELS ${hard_case_all_models}
                   OUTPUT_DIR "${hard_case_dir}" STRATEGY householder SUFFIX _householder)

add_library(impactgen_hard_cases STATIC "${CMAKE_CURRENT_LIST_DIR}/hard_cases.cpp"
                                        "${CMAKE_CURRENT_LIST_DIR}/hard_case_eval.cpp"
                                        "${CMAKE_CURRENT_LIST_DIR}/jacobi_eigen.cpp")
target_include_directories(impactgen_hard_cases PUBLIC "${CMAKE_CURRENT_LIST_DIR}")
target_link_libraries(impactgen_hard_cases
                      PUBLIC impactgen::generator impactgen::runtime
                      PRIVATE impactgen_hard_headers_auto impactgen_hard_headers_cofactor
                              impactgen_hard_headers_qr impactgen_hard_headers_householder
                              impactgen_example_headers)
target_compile_definitions(impactgen_hard_cases PRIVATE
                           IMPACTGEN_SOURCE_DIR="${impactgen_SOURCE_DIR}")
